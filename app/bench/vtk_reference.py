#!/usr/bin/python3
"""VTK's CPU ray caster on the volume and view vseeds-bench describes; prints timings as JSON.

Usage: vtk_reference.py REQUEST.json  (written by vseeds-bench; see bench_vtk.cpp for the keys)
Timings are raw lists in ms, wall and process CPU time ("_cpu"); vseeds-bench takes the medians,
as it does for its own numbers.
"""
import json
import sys
import time

import numpy as np
import vtk
from vtk.util import numpy_support


def volume_data(req):
    values = np.fromfile(req["raw"], dtype=np.float32)
    image = vtk.vtkImageData()
    image.SetDimensions(*req["dims"])
    image.SetSpacing(*req["spacing"])
    image.SetOrigin(0.0, 0.0, 0.0)  # voxel (i,j,k) at (i,j,k)*spacing, as in core/README.md, Coordinates
    scalars = numpy_support.numpy_to_vtk(values, deep=True, array_type=vtk.VTK_FLOAT)
    scalars.SetName("values")
    image.GetPointData().SetScalars(scalars)
    return image


def set_colour(prop, keys):
    colour = prop.GetRGBTransferFunction()
    colour.RemoveAllPoints()
    for v, r, g, b in keys:
        colour.AddRGBPoint(v, r, g, b)


def set_opacity(prop, points):
    opacity = prop.GetScalarOpacity()
    opacity.RemoveAllPoints()
    for v, a in points:
        opacity.AddPoint(v, a)


def make_property(req):
    prop = vtk.vtkVolumeProperty()
    prop.SetColor(vtk.vtkColorTransferFunction())
    prop.SetScalarOpacity(vtk.vtkPiecewiseFunction())
    set_colour(prop, req["maps"]["colour"])
    set_opacity(prop, req["maps"]["opacity"])
    # Our opacity map is defined per voxel step dt0; VTK's per unit distance unless told.
    prop.SetScalarOpacityUnitDistance(req["dt0"])
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOn()
    light = req["lighting"]
    prop.SetAmbient(light["ka"])
    prop.SetDiffuse(light["kd"])
    prop.SetSpecular(light["ks"])
    prop.SetSpecularPower(light["m"])
    return prop


def make_mapper(req, image, step_voxels):
    mapper = vtk.vtkFixedPointVolumeRayCastMapper()
    mapper.SetInputData(image)
    mapper.SetNumberOfThreads(req["threads"])
    mapper.SetAutoAdjustSampleDistances(0)
    mapper.SetImageSampleDistance(1.0)  # one ray per pixel, as ours
    set_step(mapper, req, step_voxels)
    return mapper


def set_step(mapper, req, step_voxels):
    distance = step_voxels * req["dt0"]
    mapper.SetSampleDistance(distance)
    mapper.SetInteractiveSampleDistance(distance)


def set_camera(renderer, req, eye_dir):
    cam = renderer.GetActiveCamera()
    c = req["camera"]
    target = np.array(c["target"])
    diag = float(np.linalg.norm((np.array(req["dims"]) - 1) * np.array(req["spacing"])))
    cam.ParallelProjectionOn()
    cam.SetFocalPoint(*target)
    cam.SetPosition(*(target + np.array(eye_dir) * 2.0 * diag))
    cam.SetViewUp(*c["up"])
    cam.SetParallelScale(0.5 * c["height"])  # half the view height, like our camera.height / 2
    renderer.ResetCameraClippingRange()


class Pipeline:
    """One window, renderer and volume; the mapper can be rebuilt to time a first render."""

    def __init__(self, req, image, size):
        self.req, self.image = req, image
        self.window = vtk.vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetSize(size, size)
        self.renderer = vtk.vtkRenderer()
        self.renderer.SetBackground(0.0, 0.0, 0.0)
        self.window.AddRenderer(self.renderer)
        self.prop = make_property(req)
        self.volume = vtk.vtkVolume()
        self.volume.SetProperty(self.prop)
        self.renderer.AddVolume(self.volume)
        self.new_mapper(req["step"])
        self.eye = 0
        set_camera(self.renderer, req, req["camera"]["eye_dir"])
        self.edited = False
        self.coloured = False

    def new_mapper(self, step):
        self.mapper = make_mapper(self.req, self.image, step)
        self.volume.SetMapper(self.mapper)

    def render_ms(self):
        """Wall and process CPU time (all threads) of one Render(), in ms."""
        cpu, start = time.process_time(), time.perf_counter()
        self.window.Render()
        return 1000.0 * (time.perf_counter() - start), 1000.0 * (time.process_time() - cpu)

    def toggle_camera(self):
        self.eye ^= 1
        c = self.req["camera"]
        set_camera(self.renderer, self.req, c["eye_dir_moved"] if self.eye else c["eye_dir"])

    def toggle_opacity(self):
        self.edited = not self.edited
        set_opacity(self.prop, (self.req["maps_edited"] if self.edited else self.req["maps"])["opacity"])

    def toggle_colour(self):
        self.coloured = not self.coloured
        set_colour(self.prop, (self.req["maps_edited"] if self.coloured else self.req["maps"])["colour"])

    def pixels(self):
        grab = vtk.vtkWindowToImageFilter()
        grab.SetInput(self.window)
        grab.ReadFrontBufferOff()
        grab.Update()
        out = grab.GetOutput()
        w, h, _ = out.GetDimensions()
        rgb = numpy_support.vtk_to_numpy(out.GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3]
        return rgb.astype(np.float64) / 255.0


def timed(action, pipeline, runs, name, out):
    """Warm-up once, then `runs` renders each after `action`: out[name] and out[name_cpu]."""
    action()
    pipeline.render_ms()
    out[name], out[name + "_cpu"] = [], []
    for _ in range(runs):
        action()
        wall, cpu = pipeline.render_ms()
        out[name].append(wall)
        out[name + "_cpu"].append(cpu)
    return out


def timing(req, image):
    result = {}
    runs = req["repeats"]
    for size in req["sizes"]:
        p = Pipeline(req, image, size)
        out = {"first": [], "first_cpu": []}
        for _ in range(runs):
            p.new_mapper(req["step"])  # a new mapper rebuilds normals and space-leaping tables
            wall, cpu = p.render_ms()
            out["first"].append(wall)
            out["first_cpu"].append(cpu)
        timed(p.toggle_opacity, p, runs, "opacity", out)
        timed(p.toggle_colour, p, runs, "colour", out)
        timed(p.toggle_camera, p, runs, "camera", out)
        result[str(size)] = out
    return result


def convergence(req, image):
    rows = []
    p = Pipeline(req, image, req["size"])
    for step in req["steps"]:
        set_step(p.mapper, req, step)
        times = timed(p.toggle_camera, p, req["repeats"], "ms", {})
        if p.eye:
            p.toggle_camera()  # back to the base view for the comparison
        p.render_ms()
        coarse = p.pixels()
        set_step(p.mapper, req, step / req["refine"])
        p.render_ms()
        fine = p.pixels()
        diff = coarse - fine
        rows.append({"step": step, "ms": times["ms"], "cpu_ms": times["ms_cpu"], "rmse": float(np.sqrt(np.mean(diff * diff))),
                     "max_abs": float(np.max(np.abs(diff)))})
    return rows


def main():
    req = json.load(open(sys.argv[1]))
    vtk.vtkMultiThreader.SetGlobalMaximumNumberOfThreads(req["threads"])
    vtk.vtkMultiThreader.SetGlobalDefaultNumberOfThreads(req["threads"])
    image = volume_data(req)
    answer = {"vtk_version": vtk.vtkVersion.GetVTKVersion(), "mode": req["mode"]}
    if req["mode"] == "timing":
        answer["timing"] = timing(req, image)
    else:
        answer["convergence"] = convergence(req, image)
    json.dump(answer, sys.stdout, indent=1)


if __name__ == "__main__":
    main()
