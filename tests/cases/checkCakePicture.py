#!/usr/bin/env python3
"""Check a picture of tutorials/tools/renderCake.py against the case's
particle file: checkCakePicture.py <case> <picture.png>

The beads are flat-shaded in the palette colour of agglomerate id modulo the
palette length, the porosity in grey. Independent reference: the agglomerate
ids of the last frame of VTK/particles.vtp.series, read with VTK's reader
($VTP_ARRAYS). A pixel has palette colour k when every channel is within
TOLERANCE of it. Checks, with the thresholds below:
  - every palette colour in the picture (more than MIN_PIXELS pixels) belongs
    to an agglomerate of the file;
  - the colour of the largest agglomerate (by beads) is in the picture;
  - at least half of the colours of the file are in the picture (beads
    behind beads hide some);
  - beads cover at least MIN_BEAD_FRACTION of the picture and the grey
    porosity plane at least MIN_GREY_FRACTION.
"""
import collections
import json
import os
import subprocess
import sys

import matplotlib.image
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "tutorials", "tools"))
from renderCake import PALETTE, BACKGROUND  # noqa: E402

TOLERANCE = 2          # per channel, 0-255
MIN_PIXELS = 20
MIN_BEAD_FRACTION = 0.01
MIN_GREY_FRACTION = 0.05


def agglomerateIds(case):
    with open(os.path.join(case, "VTK", "particles.vtp.series")) as f:
        last = json.load(f)["files"][-1]["name"]
    out = subprocess.run([os.environ["VTP_ARRAYS"], os.path.join(case, "VTK", last), "agglomerate"],
                         check=True, capture_output=True, text=True).stdout
    return [int(float(v)) for v in out.split()]


def main(case, picture):
    image = matplotlib.image.imread(picture)
    rgb = np.rint(255 * image[:, :, :3]).astype(int)
    pixels = rgb.shape[0] * rgb.shape[1]
    ids = agglomerateIds(case)
    beadsOfColour = collections.Counter(i % len(PALETTE) for i in ids)
    counts = {k: int(np.all(np.abs(rgb - np.array(c)) <= TOLERANCE, axis=2).sum())
              for k, c in enumerate(PALETTE)}
    seen = {k for k, n in counts.items() if n > MIN_PIXELS}
    grey = (np.ptp(rgb, axis=2) <= TOLERANCE) & np.any(np.abs(rgb - np.array(BACKGROUND)) > TOLERANCE, axis=2)
    beadFraction = sum(counts.values()) / pixels
    greyFraction = grey.sum() / pixels
    largest = beadsOfColour.most_common(1)[0][0]
    print("beads %d, agglomerate colours in the file %s, in the picture %s" %
          (len(ids), sorted(beadsOfColour), sorted(seen)))
    print("bead pixels %.3f, porosity (grey) pixels %.3f of the picture" % (beadFraction, greyFraction))
    failures = []
    if not seen <= set(beadsOfColour):
        failures.append("colours of no agglomerate in the picture: %s" % sorted(seen - set(beadsOfColour)))
    if largest not in seen:
        failures.append("the largest agglomerate's colour %d is not in the picture" % largest)
    if 2 * len(seen & set(beadsOfColour)) < len(beadsOfColour):
        failures.append("fewer than half of the file's agglomerate colours in the picture")
    if beadFraction < MIN_BEAD_FRACTION:
        failures.append("beads cover %.3f of the picture, expected >= %g" % (beadFraction, MIN_BEAD_FRACTION))
    if greyFraction < MIN_GREY_FRACTION:
        failures.append("porosity covers %.3f of the picture, expected >= %g" % (greyFraction, MIN_GREY_FRACTION))
    for f in failures:
        print("FAILED: " + f, file=sys.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: checkCakePicture.py <case> <picture.png>")
    sys.exit(main(*sys.argv[1:]))
