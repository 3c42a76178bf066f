#------------------------------------------------------------------------------
# fiberFoam | particle-level simulation of magnetorheological fiber suspensions
#------------------------------------------------------------------------------
# Script
#     bin/fiberSnapshot.py
#
# Description
#     The ParaView part of bin/fiberSnapshot (run it through that wrapper):
#     reads the rods of VTK/fiberCloud/fiberCloud.vtk.series at one time and
#     the OpenFOAM case, slices U at the y mid-plane, draws the slice behind
#     the rods, looks from the -y side (x right, z up, parallel projection)
#     and saves a PNG.
#
# Usage
#     xvfb-run -a pvbatch bin/fiberSnapshot.py <caseDir> [time] [output.png]
#------------------------------------------------------------------------------

import glob
import json
import os
import sys

from paraview import servermanager
from paraview.simple import (
    ColorBy, CreateRenderView, GetColorTransferFunction, GetScalarBar,
    LegacyVTKReader, OpenFOAMReader, Outline, SaveScreenshot, Show, Slice, Text)

imageSize = [1300, 1000]


def die(message):
    print("fiberSnapshot: error: " + message, file=sys.stderr)
    sys.exit(1)


def note(message):
    print("fiberSnapshot: " + message)


def parseArguments(args):
    """Case directory, requested time ('latest' or a number) and output."""
    if not 1 <= len(args) <= 3:
        die("usage: bin/fiberSnapshot <caseDir> [time] [output.png]")
    caseDir = os.path.abspath(args[0])
    rest = args[1:]
    output = None
    if rest and rest[-1].lower().endswith(".png"):
        output = os.path.abspath(rest.pop())
    if len(rest) > 1:
        die("the output file must end in .png: " + rest[-1])
    wanted = rest[0] if rest else "latest"
    if wanted != "latest":
        try:
            float(wanted)
        except ValueError:
            die("time must be a number or 'latest', not '%s'" % wanted)
    if not os.path.isdir(os.path.join(caseDir, "system")):
        die("%s is not an OpenFOAM case (no system/ directory)" % args[0])
    return caseDir, wanted, output


def pickTime(times, wanted, what):
    """Index of the requested time in a sorted list of times."""
    if not times:
        die("%s has no write times" % what)
    if wanted == "latest":
        return len(times) - 1
    t = float(wanted)
    i = min(range(len(times)), key=lambda k: abs(times[k] - t))
    if abs(times[i] - t) > 1e-9*max(1.0, abs(t)):
        shown = ", ".join("%g" % s for s in times[:5])
        if len(times) > 5:
            shown += ", ..., %g" % times[-1]
        die("%s has no time %s (times: %s)" % (what, wanted, shown))
    return i


def readSeries(caseDir):
    """(time, timeName, file) of each rod file, sorted; None without rods."""
    seriesFile = os.path.join(caseDir, "VTK", "fiberCloud",
                              "fiberCloud.vtk.series")
    if not os.path.isfile(seriesFile):
        return None
    with open(seriesFile) as f:
        entries = json.load(f)["files"]
    series = []
    for e in entries:
        name = e["name"]
        timeName = name[len("fiberCloud_"):-len(".vtk")]
        series.append((float(e["time"]), timeName,
                       os.path.join(os.path.dirname(seriesFile), name)))
    return sorted(series)


def openFlow(foamFile, caseDir, time):
    """The OpenFOAM reader, reconstructed or decomposed (whichever has the
    time closest to time, or the later latest time when time is None), and
    its sorted times."""
    foam = OpenFOAMReader(FileName=foamFile)
    foam.MeshRegions = ["internalMesh"]
    foam.SkipZeroTime = 0
    caseTypes = ["Reconstructed Case"]
    if os.path.isdir(os.path.join(caseDir, "processor0")):
        caseTypes.append("Decomposed Case")
    best = None
    for caseType in caseTypes:
        foam.CaseType = caseType
        foam.UpdatePipelineInformation()
        values = foam.TimestepValues
        times = sorted(values if hasattr(values, "__len__") else [values])
        if not times:
            continue
        if time is None:
            score = -times[-1]
        else:
            score = min(abs(s - time) for s in times)
        if best is None or score < best[0]:
            best = (score, caseType, times)
    if best is None:
        die("%s has no time directories with a mesh" % caseDir)
    foam.CaseType = best[1]
    foam.UpdatePipelineInformation()
    return foam, best[2]


def bounds(source, time):
    source.UpdatePipeline(time)
    return source.GetDataInformation().GetBounds()


def main():
    caseDir, wanted, output = parseArguments(sys.argv[1:])
    caseName = os.path.basename(caseDir)

    # Rods: the series' file at the requested time
    series = readSeries(caseDir)
    rods = None
    if series:
        i = pickTime([s[0] for s in series], wanted,
                     "VTK/fiberCloud/fiberCloud.vtk.series")
        time, timeName, rodFile = series[i]
        rods = LegacyVTKReader(FileNames=[rodFile])
    else:
        note("no VTK/fiberCloud/fiberCloud.vtk.series in %s: no fibers "
             "drawn" % caseDir)

    # Flow: the case's own .foam file, or a temporary one
    foamFiles = sorted(glob.glob(os.path.join(caseDir, "*.foam"))
                       + glob.glob(os.path.join(caseDir, "*.OpenFOAM")))
    temporary = None
    if foamFiles:
        foamFile = foamFiles[0]
    else:
        foamFile = temporary = os.path.join(caseDir, "fiberSnapshot.foam")
        open(temporary, "w").close()
    try:
        foam, foamTimes = openFlow(foamFile, caseDir,
                                   time if rods is not None else None)
        if rods is None:
            i = pickTime(foamTimes, wanted, caseDir)
            time, timeName = foamTimes[i], "%g" % foamTimes[i]
        flowTime = min(foamTimes, key=lambda s: abs(s - time))
        if abs(flowTime - time) > 1e-9*max(1.0, abs(time)):
            note("no flow field at t = %s: the slice is at t = %g"
                 % (timeName, flowTime))
        if "U" not in foam.CellArrays.Available:
            die("%s has no field U" % caseDir)
        foam.CellArrays = ["U"]

        if output is None:
            output = os.path.join(caseDir, "VTK",
                                  "fiberSnapshot_%s.png" % timeName)
        render(caseName, foam, rods, time, flowTime, timeName, output)
    finally:
        if temporary:
            os.remove(temporary)


def render(caseName, foam, rods, time, flowTime, timeName, output):
    box = bounds(foam, flowTime)
    yMid = 0.5*(box[2] + box[3])
    seen = list(box)
    nFibers = 0
    if rods is not None:
        rodBox = bounds(rods, time)
        data = servermanager.Fetch(rods)
        ids = data.GetCellData().GetArray("fiberId")
        if ids is not None and ids.GetNumberOfTuples():
            nFibers = len({int(ids.GetValue(k))
                           for k in range(ids.GetNumberOfTuples())})
        if nFibers:
            for k in range(3):
                seen[2*k] = min(seen[2*k], rodBox[2*k])
                seen[2*k + 1] = max(seen[2*k + 1], rodBox[2*k + 1])

    view = CreateRenderView()
    view.ViewSize = imageSize
    view.ViewTime = flowTime
    view.Background = [1, 1, 1]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    view.OrientationAxesVisibility = 1
    view.OrientationAxesLabelColor = [0, 0, 0]

    # |U| on the mid-plane, moved behind everything else along y
    cut = Slice(Input=foam)
    cut.SliceType = "Plane"
    cut.SliceType.Origin = [0.5*(box[0] + box[1]), yMid,
                            0.5*(box[4] + box[5])]
    cut.SliceType.Normal = [0, 1, 0]
    cut.UpdatePipeline(flowTime)
    cutDisplay = Show(cut, view)
    ColorBy(cutDisplay, ("POINTS", "U", "Magnitude"))
    lut = GetColorTransferFunction("U")
    lut.ApplyPreset("Viridis (matplotlib)", True)
    info = cut.GetDataInformation().GetPointDataInformation()
    uMax = info.GetArrayInformation("U").GetComponentRange(-1)[1]
    lut.RescaleTransferFunction(0.0, uMax if uMax > 0 else 1.0)
    lut.AutomaticRescaleRangeMode = "Never"
    cutDisplay.Position = [0, seen[3] - yMid + 0.01*(box[3] - box[2]), 0]
    cutDisplay.Ambient = 1.0
    cutDisplay.Diffuse = 0.0
    cutDisplay.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.Title = "velocity magnitude [m/s]"
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    bar.WindowLocation = "Any Location"
    bar.Position = [0.87, 0.25]
    bar.ScalarBarLength = 0.5

    # The box's edges
    edges = Show(Outline(Input=foam), view)
    edges.AmbientColor = edges.DiffuseColor = [0, 0, 0]

    if nFibers:
        rodDisplay = Show(rods, view)
        ColorBy(rodDisplay, None)
        rodDisplay.AmbientColor = rodDisplay.DiffuseColor = [0.85, 0.1, 0.1]
        rodDisplay.Specular = 0.4

    title = Text(Text="%s   t = %s s   %d fiber%s   velocity magnitude on "
                 "y = %g m" % (caseName, timeName, nFibers,
                               "" if nFibers == 1 else "s", yMid))
    titleDisplay = Show(title, view)
    titleDisplay.Color = [0, 0, 0]
    titleDisplay.FontSize = 14
    titleDisplay.WindowLocation = "Upper Left Corner"

    # From the -y side: x to the right, z up; the box and all rods in view
    centre = [0.5*(seen[0] + seen[1]), yMid, 0.5*(seen[4] + seen[5])]
    width, height = seen[1] - seen[0], seen[5] - seen[4]
    aspect = 0.75*imageSize[0]/imageSize[1]   # room for axes and colour bar
    view.CameraParallelProjection = 1
    view.CameraFocalPoint = centre
    view.CameraPosition = [centre[0],
                           centre[1] - 10*max(width, height, box[3] - box[2]),
                           centre[2]]
    view.CameraViewUp = [0, 0, 1]
    view.CameraParallelScale = 0.6*max(height, width/aspect)

    directory = os.path.dirname(output)
    if directory and not os.path.isdir(directory):
        os.makedirs(directory)
    SaveScreenshot(output, view, ImageResolution=imageSize)
    note("%s (t = %s s, %d fiber%s)"
         % (output, timeName, nFibers, "" if nFibers == 1 else "s"))


main()

#------------------------------------------------------------------------------
