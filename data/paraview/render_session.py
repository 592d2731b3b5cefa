#!/usr/bin/env pvbatch
# SPDX-License-Identifier: BSD-3-Clause
# render_session.py: a quatview camera session rendered with ParaView.
#
# Written by quatview (exportParaViewScript); self-contained. The camera and
# the object matrices of every frame are listed below as quatview computes
# them, so ParaView's own interpolation is never used. The meshes are read
# from paths relative to this script's folder (move them together).
#
#   xvfb-run -a pvbatch render_session.py [--out DIR] [--cameras-json FILE]
#          [--mask-background] [--part I/N] [--redistribute]
#   xvfb-run -a mpiexec -n 4 pvbatch --no-mpi render_session.py
#       four independent processes, each renders every 4th frame
#   xvfb-run -a mpiexec -n 4 pvbatch render_session.py --redistribute
#       one parallel server: every frame rendered by all ranks together
#
# pvbatch needs ParaView's Python modules on PYTHONPATH; quatview's
# scripts/setup-paraview.sh installs them and prints the path. See
# docs/scaling.md in quatview's sources.
import argparse
import bisect
import json
import os
import sys
import traceback

# ---- written by quatview for this session ----


def fail(message):
    sys.stderr.write("render_session.py: %s\n" % message)
    sys.stderr.flush()
    # Under mpiexec the other ranks wait for this one: leave at once, so the
    # launcher ends the job instead of letting it hang.
    os._exit(1)


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        self.print_usage(sys.stderr)
        fail(message)


def parse_args(argv):
    p = _Parser(prog="render_session.py",
                description="Renders the quatview session %s (%d frames, %dx%d) with ParaView."
                % (SOURCE_SESSION, len(FRAMES), WIDTH, HEIGHT))
    p.add_argument("--out", metavar="DIR",
                   help="folder for frame_%%05d.png (default: frames beside this script)")
    p.add_argument("--cameras-json", metavar="FILE",
                   help="write the camera ParaView has after rendering each frame; with --part"
                        " or split across processes, FILE gets .partI before its extension")
    p.add_argument("--mask-background", action="store_true",
                   help="solid black background and unlit white surfaces: silhouette masks")
    p.add_argument("--part", metavar="I/N",
                   help="render only the frames i with i %% N == I (default: this process's"
                        " share under 'mpiexec pvbatch --no-mpi', else every frame)")
    p.add_argument("--redistribute", action="store_true",
                   help="under 'mpiexec pvbatch' (MPI): spread each mesh over the ranks with"
                        " RedistributeDataSet, for data-parallel rendering")
    return p.parse_args(argv)


def parse_part(text):
    try:
        i, n = (int(x) for x in text.split("/"))
    except ValueError:
        fail("--part: expected I/N, got %r" % text)
    if n < 1 or not 0 <= i < n:
        fail("--part: %r is not I/N with 0 <= I < N" % text)
    return i, n


# Launchers that start independent processes (pvbatch --no-mpi) tell each its
# rank through the environment.
_LAUNCHER_RANKS = (("OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"),  # Open MPI
                   ("PMI_RANK", "PMI_SIZE"),                          # MPICH, Intel MPI
                   ("MV2_COMM_WORLD_RANK", "MV2_COMM_WORLD_SIZE"))    # MVAPICH


def launcher_part():
    for rank_name, size_name in _LAUNCHER_RANKS:
        try:
            r, n = int(os.environ[rank_name]), int(os.environ[size_name])
        except (KeyError, ValueError):
            continue
        if n >= 1 and 0 <= r < n:
            return r, n
    return 0, 1


def has(proxy, name):
    return proxy.GetProperty(name) is not None


def matrix_at(changes, starts, frame):
    # changes: [(first frame, matrix)] sorted by frame, from frame 0; starts: their frames.
    return changes[max(bisect.bisect_right(starts, frame) - 1, 0)][1]


def write_json(path, document):
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)
    tmp = os.path.join(folder, ".%s.tmp%d" % (os.path.basename(path), os.getpid()))
    with open(tmp, "w") as f:
        json.dump(document, f, indent=1)
        f.write("\n")
    os.replace(tmp, path)


def setup_view(pv, args):
    view = pv.CreateView("RenderView")
    view.ViewSize = [WIDTH, HEIGHT]
    view.OrientationAxesVisibility = 0
    if has(view, "CenterAxesVisibility"):
        view.CenterAxesVisibility = 0
    if has(view, "UseFXAA"):
        view.UseFXAA = 0  # quatview draws without anti-aliasing
    if has(view, "BackgroundColorMode"):  # ParaView 5.10 and later
        if has(view, "UseColorPaletteForBackground"):
            view.UseColorPaletteForBackground = 0
        view.BackgroundColorMode = "Single Color" if args.mask_background else "Gradient"
    else:
        view.UseGradientBackground = 0 if args.mask_background else 1
    if args.mask_background:
        view.Background = [0.0, 0.0, 0.0]
    else:
        view.Background = BACKGROUND_BOTTOM
        view.Background2 = BACKGROUND_TOP
    # quatview lights the scene with VTK's headlight alone.
    if has(view, "UseLight"):
        view.UseLight = 0
    if hasattr(pv, "AddLight") and has(view, "AdditionalLights"):
        light = pv.AddLight(view=view)
        light.Coords = "Headlight"
        light.Intensity = 1.0
    elif has(view, "LightSwitch"):
        view.LightSwitch = 1
    return view


def threshold(pv, source, path, kept):
    """quatview's Show only: the cells whose value is in [min, max] (a point
    array: all of a cell's points), whose outer surface ParaView shows."""
    array, low, high = kept
    name = array.decode("utf-8")
    if name in source.CellData.keys():
        association = "CELLS"
    elif name in source.PointData.keys():
        association = "POINTS"
    else:
        fail("%s: no array %r to show only a range of" % (path, name))
    t = pv.Threshold(Input=source)
    t.Scalars = [association, name]
    if has(t, "LowerThreshold"):  # ParaView 5.10 and later
        t.LowerThreshold = low
        t.UpperThreshold = high
        t.ThresholdMethod = "Between"
    else:
        t.ThresholdRange = [low, high]
    t.AllScalars = 1
    # The kept cells' outer surface, as quatview draws it.
    surface = pv.ExtractSurface(Input=t)
    surface.UpdatePipeline()
    return surface


def show_mesh(pv, view, path, args, parallel, needs_clip, coloring, kept=None):
    source = pv.OpenDataFile(path)
    if source is None:
        fail("%s: ParaView has no reader for this file" % path)
    source.UpdatePipeline()
    if kept is not None:
        source = threshold(pv, source, path, kept)
    info = source.GetDataInformation()
    if (not args.mask_background and "Normals" not in source.PointData.keys()
            and info.GetDataSetTypeAsString() == "vtkPolyData"):
        # quatview computes vertex normals for a mesh without them: smooth
        # shading. ParaView's OBJ reader gives every face its own corners, so
        # merge them first (OpenMesh shares them).
        source = pv.Clean(Input=source)
        source.Tolerance = 0.0
        source = pv.GenerateSurfaceNormals(Input=source)
        source.Splitting = 0
    if args.redistribute and parallel:
        if hasattr(pv, "RedistributeDataSet"):
            source = pv.RedistributeDataSet(Input=source)
        else:
            source = pv.D3(Input=source)
    display = pv.Show(source, view)
    style(pv, display, source, args, coloring, view)
    if not needs_clip:
        return display, None, None
    # The section plane: a Clip of the same data, shown in the frames that
    # have a plane instead of the whole mesh (set_clip).
    clip = pv.Clip(Input=source)
    clip.ClipType = "Plane"
    if has(clip, "Invert"):
        clip.Invert = 0  # keep the side the normal points into, as quatview does
    if has(clip, "Crinkleclip"):
        clip.Crinkleclip = 0
    clipped = pv.Show(clip, view)
    style(pv, clipped, source, args, coloring, None)
    # quatview draws the inside of a cut (the back faces) in its own colour;
    # ParaView's back-face representation is not moved by UserTransform
    # (5.11), so the inside keeps the surface colour here.
    clipped.Visibility = 0
    return display, clip, clipped


def color_by_field(pv, display, coloring, view):
    # quatview's colouring: the same control points over the same scale, in
    # RGB, NaN in its colour; lit so a face toward the light shows the map's
    # colour (ambient + diffuse = 1, no highlight), as quatview draws it.
    _, array, association, points, log, title, label_values = coloring
    array = array.decode("utf-8")
    display.Ambient = 0.15
    display.Diffuse = 0.85
    display.Specular = 0.0
    pv.ColorBy(display, (association, array))
    display.MapScalars = 1
    display.InterpolateScalarsBeforeMapping = 1
    lut = pv.GetColorTransferFunction(array)  # one per mesh: the array names differ
    lut.ColorSpace = "RGB"
    lut.AutomaticRescaleRangeMode = "Never"
    lut.UseLogScale = 1 if log else 0
    lut.RGBPoints = points
    lut.NanColor = NAN_COLOR
    lut.ScalarRangeInitialized = 1
    if view is not None and title is not None:
        # quatview's bar: its title (the component named: "displacement Z"),
        # its tick labels at the same values (the numbers as quatview writes
        # them, so "%g" writes the same words), the ends as quatview writes
        # them, all inside the view.
        bar = pv.GetScalarBar(lut, view)
        bar.Title = title.decode("utf-8")
        bar.ComponentTitle = ""
        bar.HorizontalTitle = 1  # above the bar, as quatview's
        bar.TitleJustification = "Right"
        bar.AddRangeLabels = 1  # the ends, to 3 significant digits
        bar.RangeLabelFormat = "%-.3g"
        bar.AutomaticLabelFormat = 0
        bar.LabelFormat = "%-.6g"
        bar.UseCustomLabels = 1
        bar.CustomLabels = label_values
        bar.DrawTickLabels = 1
        bar.DrawTickMarks = 1
        bar.WindowLocation = "Any Location"
        bar.Position = [0.86, 0.2]  # its labels and title clear of the right edge
        bar.ScalarBarLength = 0.55
        bar.Visibility = 1
        if has(bar, "TitleFontSize"):
            bar.TitleFontSize = 13
            bar.LabelFontSize = 13


def style(pv, display, source, args, coloring=None, view=None):
    display.Representation = "Surface"
    if args.mask_background:
        display.ColorArrayName = ["POINTS", ""]  # solid colour
        display.AmbientColor = [1.0, 1.0, 1.0]
        display.DiffuseColor = [1.0, 1.0, 1.0]
        display.Ambient = 1.0
        display.Diffuse = 0.0
        display.Specular = 0.0
        return
    display.AmbientColor = SURFACE_COLOR
    display.DiffuseColor = SURFACE_COLOR
    display.Ambient = 0.08
    display.Diffuse = 0.85
    display.Specular = 0.25
    display.SpecularPower = 30.0
    display.Interpolation = "Gouraud"
    if coloring is not None:
        color_by_field(pv, display, coloring, view)
        return
    colours = [n for n in ("RGB", "RGBA") if n in source.PointData.keys()]
    if colours:  # vertex colours from the file, shown as they are (as quatview does)
        pv.ColorBy(display, ("POINTS", colours[0]))
        display.MapScalars = 0
    else:
        display.ColorArrayName = ["POINTS", ""]


def set_clip(shown, plane):
    display, clip, clipped = shown
    if clip is None:
        return
    if plane is not None:
        clip.ClipType.Origin = plane[0]
        clip.ClipType.Normal = plane[1]
    display.Visibility = 0 if plane is not None else 1
    clipped.Visibility = 1 if plane is not None else 0


def camera_record(camera):
    return {"position": list(camera.GetPosition()),
            "focal_point": list(camera.GetFocalPoint()),
            "view_up": list(camera.GetViewUp()),
            "view_angle": camera.GetViewAngle(),
            "parallel": bool(camera.GetParallelProjection()),
            "parallel_scale": camera.GetParallelScale(),
            "clipping_range": list(camera.GetClippingRange())}


def main():
    args = parse_args(sys.argv[1:])
    here = os.path.dirname(os.path.realpath(globals().get("__file__") or sys.argv[0]))
    try:
        from paraview import servermanager
        import paraview.simple as pv
    except ImportError as e:
        fail("cannot import ParaView's Python modules (%s): run pvbatch with the PYTHONPATH"
             " that quatview's scripts/setup-paraview.sh prints" % e)

    pm = servermanager.vtkProcessModule.GetProcessModule()
    mpi_rank, mpi_ranks = pm.GetPartitionId(), pm.GetNumberOfLocalPartitions()
    if args.part:
        part, parts = parse_part(args.part)
    elif mpi_ranks > 1:
        # One parallel server ('mpiexec pvbatch'): only rank 0 runs this script
        # (all ranks with --symmetric, rank 0's camera winning), and every
        # render is a collective of all ranks. Splitting frames by rank here
        # would lose frames or deadlock: render them all, together.
        part, parts = 0, 1
    else:
        part, parts = launcher_part()
    root = mpi_rank == 0
    out = os.path.abspath(args.out) if args.out else os.path.join(here, "frames")
    if root:
        os.makedirs(out, exist_ok=True)
    if args.redistribute and mpi_ranks == 1 and root:
        print("render_session.py: --redistribute has no effect without MPI ranks", flush=True)

    paths = []
    for m, (name, rel) in enumerate(MESHES):
        if m in COLORINGS:  # the mesh as quatview wrote it, with the array it colours by
            rel = COLORINGS[m][0]
        path = os.path.realpath(os.path.join(here, os.fsdecode(rel)))
        if not os.path.isfile(path):
            fail("mesh %s: no such file %s" % (name.decode("utf-8", "replace"), path))
        paths.append(path)

    view = setup_view(pv, args)
    displays = [show_mesh(pv, view, p, args, mpi_ranks > 1,
                          any(c[1] is not None for c in CLIPS[m]), COLORINGS.get(m),
                          THRESHOLDS.get(m))
                for m, p in enumerate(paths)]
    # ParaView resets the camera on the first render: the frames' cameras come after it.
    pv.Render(view)

    frames = [i for i in range(len(FRAMES)) if i % parts == part]
    starts = [[c[0] for c in MATRICES[m]] for m in range(len(displays))]
    clip_starts = [[c[0] for c in CLIPS[m]] for m in range(len(displays))]
    records = []
    for i in frames:
        time, session_time, eye, focal, up, angle, parallel, scale = FRAMES[i]
        for m, shown in enumerate(displays):
            # like quatview's actor user matrix: the data stay, the drawing moves
            matrix = matrix_at(MATRICES[m], starts[m], i)
            for display in shown[0], shown[2]:
                if display is not None:
                    display.UserTransform = matrix
            set_clip(shown, matrix_at(CLIPS[m], clip_starts[m], i))
        view.CameraPosition = eye
        view.CameraFocalPoint = focal
        view.CameraViewUp = up
        view.CameraViewAngle = angle
        view.CameraParallelProjection = parallel
        view.CameraParallelScale = scale
        if DATA_TIMES[i] is not None:
            view.ViewTime = DATA_TIMES[i]  # the series show their step at it, as quatview's
        pv.Render(view)  # ParaView sets the clipping range from the visible bounds
        name = "frame_%05d.png" % i
        pv.SaveScreenshot(os.path.join(out, name), view, ImageResolution=[WIDTH, HEIGHT])
        record = {"frame": i, "time": time, "session_time": session_time, "file": name}
        record.update(camera_record(view.GetActiveCamera()))
        records.append(record)
        if root:
            print("render_session.py: frame %d of %d: %s" % (i + 1, len(FRAMES),
                                                               os.path.join(out, name)), flush=True)

    if args.cameras_json and root:
        path = args.cameras_json
        if parts > 1:
            stem, ext = os.path.splitext(path)
            path = "%s.part%d%s" % (stem, part, ext)
        sm = servermanager.vtkSMProxyManager
        write_json(path, {
            "format": "quatview-paraview-cameras",
            "version": 1,
            "paraview_version": "%d.%d.%d" % (sm.GetVersionMajor(), sm.GetVersionMinor(),
                                              sm.GetVersionPatch()),
            "session": SOURCE_SESSION,
            "size": [WIDTH, HEIGHT],
            "fps": FPS,
            "frame_count": len(FRAMES),
            "part": [part, parts],
            "mpi_ranks": mpi_ranks,
            "mask_background": bool(args.mask_background),
            "frames": records})
    if root:
        print("render_session.py: %d frames in %s" % (len(frames), out), flush=True)


if __name__ == "__main__":
    try:
        main()
    except SystemExit as e:  # --help, or a bad option: leave at once (see fail())
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(e.code if isinstance(e.code, int) else 1)
    except BaseException:
        traceback.print_exc()
        fail("failed (the traceback above says where)")
