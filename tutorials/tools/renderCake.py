#!/usr/bin/env pvbatch
"""Picture of a case at its last written time, seen along +y: the beads
(VTK/particles.vtp.series) as spheres of their diameter coloured by
agglomerate (the id modulo the palette's length: one colour per agglomerate
among neighbours, the cake one colour), and beside them, shifted by SHIFT
domain widths along x, the porosity field on the domain's back plane, in
grey (from case.foam, OpenFOAM's reader; the cakeAnalysis function object
writes it). Both are flat-shaded (ambient light only), so every pixel has
its colour map's colour exactly.

Usage (ParaView's pvbatch; Debian's ParaView is an X build, headless under
Xvfb):

    xvfb-run -a pvbatch renderCake.py <case> <picture.png> [width height]

The tutorials' Allrun call it through renderCake (beside this script),
which renders only where ParaView is installed.
"""
import os
import sys

# Bead palette (RGB 0-255): saturated, none of them grey, so that bead
# pixels are told from the grey porosity field.
PALETTE = [
    (230, 25, 75), (60, 180, 75), (255, 225, 25), (0, 130, 200),
    (245, 130, 48), (145, 30, 180), (70, 240, 240), (240, 50, 230),
    (210, 245, 60), (0, 128, 128), (170, 110, 40), (128, 0, 0),
]
BACKGROUND = (255, 255, 255)
SHIFT = 1.15  # the porosity plane's offset along x, in domain widths


def fail(message):
    sys.exit("renderCake.py: " + message)


def flat(shown):
    """Ambient light only: every pixel has its colour map's colour exactly."""
    shown.Ambient = 1.0
    shown.Diffuse = 0.0
    shown.Specular = 0.0


def lastTime(source, what):
    times = source.TimestepValues
    times = [float(t) for t in times] if hasattr(times, "__len__") else [float(times)]
    if not times:
        fail("%s has no time steps" % what)
    return times[-1]


def porosityPlane(case, view, time):
    foam = pv.OpenFOAMReader(FileName=os.path.join(case, "case.foam"))
    foam.MeshRegions = ["internalMesh"]
    foam.UpdatePipelineInformation()
    if "porosity" not in foam.CellArrays.Available:
        fail("%s/case.foam has no porosity field (the cakeAnalysis function object writes it)" % case)
    foam.CellArrays = ["porosity"]
    foam.UpdatePipeline(time)
    lo_x, hi_x, lo_y, hi_y, lo_z, hi_z = foam.GetDataInformation().GetBounds()
    plane = pv.Slice(Input=foam)
    plane.SliceType = "Plane"
    plane.SliceType.Origin = [0.5 * (lo_x + hi_x), hi_y - 1e-6 * (hi_y - lo_y), 0.5 * (lo_z + hi_z)]
    plane.SliceType.Normal = [0, 1, 0]
    beside = pv.Transform(Input=plane)
    beside.Transform = "Transform"
    beside.Transform.Translate = [SHIFT * (hi_x - lo_x), 0, 0]
    shown = pv.Show(beside, view)
    pv.ColorBy(shown, ("CELLS", "porosity"))
    flat(shown)
    lut = pv.GetColorTransferFunction("porosity")
    lut.ApplyPreset("Grayscale", True)
    lut.RescaleTransferFunction(0.0, 1.0)
    shown.SetScalarBarVisibility(view, True)
    bar = pv.GetScalarBar(lut, view)
    bar.Title = "porosity"
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    bar.WindowLocation = "Any Location"
    bar.Position = [0.83, 0.1]
    bar.RangeLabelFormat = "%.1f"
    bar.ScalarBarLength = 0.8
    return (lo_x, hi_x, lo_y, hi_y, lo_z, hi_z)


def beadSpheres(case, view, time):
    series = os.path.join(case, "VTK", "particles.vtp.series")
    if not os.path.isfile(series):
        fail("%s is missing (magFiltFoam writes it)" % series)
    beads = pv.OpenDataFile(series)
    colour = pv.PythonCalculator(Input=beads)
    colour.Expression = "inputs[0].PointData['agglomerate'] %% %d" % len(PALETTE)
    colour.ArrayName = "agglomerateColour"
    spheres = pv.Glyph(Input=colour, GlyphType="Sphere")
    spheres.OrientationArray = ["POINTS", "No orientation array"]
    spheres.ScaleArray = ["POINTS", "diameter"]
    spheres.ScaleFactor = 1.0
    spheres.GlyphMode = "All Points"
    spheres.GlyphType.ThetaResolution = 16
    spheres.GlyphType.PhiResolution = 16
    spheres.UpdatePipeline(time)
    shown = pv.Show(spheres, view)
    pv.ColorBy(shown, ("POINTS", "agglomerateColour"))
    lut = pv.GetColorTransferFunction("agglomerateColour")
    lut.InterpretValuesAsCategories = 1
    lut.Annotations = sum(([str(k), str(k)] for k in range(len(PALETTE))), [])
    lut.IndexedColors = [c / 255.0 for rgb in PALETTE for c in rgb]
    flat(shown)
    shown.SetScalarBarVisibility(view, False)
    return spheres.GetDataInformation().GetBounds()


def render(case, picture, width, height):
    global pv
    from paraview import simple as pv
    view = pv.CreateView("RenderView")
    view.ViewSize = [width, height]
    view.OrientationAxesVisibility = 0
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.Background = [c / 255.0 for c in BACKGROUND]
    view.EnableRenderOnInteraction = 0
    probe = pv.OpenFOAMReader(FileName=os.path.join(case, "case.foam"))
    time = lastTime(probe, os.path.join(case, "case.foam"))
    pv.Delete(probe)
    view.ViewTime = time
    domain = porosityPlane(case, view, time)
    beads = beadSpheres(case, view, time)
    centreX, centreZ, scale = camera(domain, beads, width, height)
    lo_y, hi_y = domain[2], domain[3]
    view.CameraFocalPoint = [centreX, 0.5 * (lo_y + hi_y), centreZ]
    view.CameraPosition = [centreX, lo_y - 20.0 * scale, centreZ]
    view.CameraViewUp = [0, 0, 1]
    view.CameraParallelProjection = 1
    view.CameraParallelScale = scale
    pv.SaveScreenshot(picture, view, ImageResolution=[width, height])
    print("renderCake.py: %s at t = %g s -> %s; camera x %.17g z %.17g scale %.17g"
          % (case, time, picture, centreX, centreZ, scale))


def camera(domain, beads, width, height):
    """Looking along +y at the xz plane (parallel projection): the beads'
    extent in z (the cake), the domain and the porosity plane beside it fill
    the picture but its right 20 %, where the porosity's colour bar is.
    Returns the picture centre's x and z and half the picture's height in
    metres."""
    lo_x, hi_x = domain[0], domain[1]
    shown = (SHIFT + 1.0) * (hi_x - lo_x)
    lo_z = max(domain[4], beads[4] - 0.05 * (beads[5] - beads[4]))
    hi_z = min(domain[5], beads[5] + 0.05 * (beads[5] - beads[4]))
    scale = 0.55 * max(hi_z - lo_z, shown / 0.8 * height / float(width))
    halfWidth = scale * width / float(height)
    return lo_x + 0.5 * shown + 0.2 * halfWidth, 0.5 * (lo_z + hi_z), scale


if __name__ == "__main__":
    if len(sys.argv) not in (3, 5):
        fail("usage: pvbatch renderCake.py <case> <picture.png> [width height]")
    size = (int(sys.argv[3]), int(sys.argv[4])) if len(sys.argv) == 5 else (900, 900)
    render(os.path.abspath(sys.argv[1]), sys.argv[2], *size)
