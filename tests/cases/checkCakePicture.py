#!/usr/bin/env python3
"""Check a picture of tutorials/tools/renderCake.py against the case's
particle file: checkCakePicture.py <case> <picture.png> (the camera read
from the last line of <case>/log.renderCake)

The beads are flat-shaded in the palette colour of agglomerate id modulo the
palette length, the porosity in grey beside them. Independent reference: the agglomerate
ids of the last frame of VTK/particles.vtp.series, read with VTK's reader
($VTP_ARRAYS). A pixel has palette colour k when every channel is within
TOLERANCE of it. Checks, with the thresholds below:
  - at the centre pixel of every bead whose own surface is the nearest to
    the camera there (parallel projection along +y; spheres drawn as discs
    of their radius, the nearest surface y - sqrt(r^2 - s^2) at distance s
    from a centre), the picture has that bead's colour, for at least
    MIN_CENTRE_MATCH of those beads (the spheres are polygons of 16 x 16
    facets, so a centre pixel near another disc's edge may show it);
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
MIN_CENTRE_MATCH = 0.9


def lastFrameArray(case, name):
    with open(os.path.join(case, "VTK", "particles.vtp.series")) as f:
        last = json.load(f)["files"][-1]["name"]
    out = subprocess.run([os.environ["VTP_ARRAYS"], os.path.join(case, "VTK", last), name],
                         check=True, capture_output=True, text=True).stdout
    return np.array([[float(v) for v in line.split()] for line in out.splitlines()])


def camera(case):
    """Picture centre x, z and half height [m] of renderCake.py's last line."""
    with open(os.path.join(case, "log.renderCake")) as f:
        words = f.read().split()
    at = words.index("camera")
    return float(words[at + 2]), float(words[at + 4]), float(words[at + 6])


def centreMatches(case, rgb, ids):
    """Fraction of the front-most beads whose centre pixel has their colour."""
    x = lastFrameArray(case, "points")
    r = 0.5 * lastFrameArray(case, "diameter")[:, 0]
    centreX, centreZ, scale = camera(case)
    height, width = rgb.shape[:2]
    perMetre = height / (2.0 * scale)
    matched = checked = 0
    for i in range(len(ids)):
        s2 = (x[:, 0] - x[i, 0]) ** 2 + (x[:, 2] - x[i, 2]) ** 2
        covering = s2 < r ** 2
        nearest = np.argmin(np.where(covering, x[:, 1] - np.sqrt(np.where(covering, r ** 2 - s2, 0.0)), np.inf))
        u = int(round(width / 2.0 + (x[i, 0] - centreX) * perMetre))
        v = int(round(height / 2.0 - (x[i, 2] - centreZ) * perMetre))
        if nearest != i or not (0 <= u < width and 0 <= v < height):
            continue
        checked += 1
        matched += bool(np.all(np.abs(rgb[v, u] - np.array(PALETTE[ids[i] % len(PALETTE)])) <= TOLERANCE))
    return matched / max(checked, 1), checked


def main(case, picture):
    image = matplotlib.image.imread(picture)
    rgb = np.rint(255 * image[:, :, :3]).astype(int)
    pixels = rgb.shape[0] * rgb.shape[1]
    ids = [int(v) for v in lastFrameArray(case, "agglomerate")[:, 0]]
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
    matchFraction, frontBeads = centreMatches(case, rgb, ids)
    print("front-most beads %d, their centre pixel in their colour: %.3f" % (frontBeads, matchFraction))
    failures = []
    if frontBeads == 0 or matchFraction < MIN_CENTRE_MATCH:
        failures.append("bead centres in their agglomerate's colour: %.3f of %d, expected >= %g"
                        % (matchFraction, frontBeads, MIN_CENTRE_MATCH))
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
