"""VTK side of the plugin tests: the phantom, the peel template and the
deformed phantom computed with PeelAway's VTK build (Debian's VTK 9.1),
written as .vti files for the ParaView tests to compare with.

    PYTHONPATH=build/lib/python3/dist-packages /usr/bin/python3 \\
        Module/ParaView/Plugin/Testing/peelaway_reference.py <folder>
"""

import os
import sys

import peelaway
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

import peelaway_plugin_scene as scene


def write(image, path):
    writer = vtkXMLImageDataWriter()
    writer.SetInputData(image)
    writer.SetFileName(path)
    if not writer.Write():
        raise SystemExit(f"error: could not write {path}")


def main(folder):
    os.makedirs(folder, exist_ok=True)
    phantom = peelaway.vtkPeelPhantomSource()
    phantom.SetDimensions(*scene.DIMENSIONS)
    phantom.Update()
    template = peelaway.vtkPeelTemplateSource()
    template.SetResolution(*scene.TEMPLATE_RESOLUTION)
    template.SetAngle(scene.PEEL["Angle"])
    template.Update()
    peel = peelaway.vtkPeel()
    peel.SetTemplateResolution(*scene.TEMPLATE_RESOLUTION)
    for name, value in scene.PEEL.items():
        getattr(peel, "Set" + name)(value) if not isinstance(value, list) else \
            getattr(peel, "Set" + name)(*value)
    deform = peelaway.vtkPeelDeformFilter()
    deform.SetInputConnection(phantom.GetOutputPort(0))
    deform.SetPeel(peel)
    deform.SetViewVector(*scene.VIEW_VECTOR)
    deform.SetEmptyValue(scene.EMPTY_VALUE)
    deform.Update()
    # The same peel in Fixed mode, placed by a box.
    boxed = peelaway.vtkPeel()
    boxed.SetTemplateResolution(*scene.TEMPLATE_RESOLUTION)
    boxed.SetAngle(scene.PEEL["Angle"])
    boxed.SetOrientationModeToFixed()
    for name, value in scene.BOX.items():
        getattr(boxed, "Set" + name)(*value)
    fixed = peelaway.vtkPeelDeformFilter()
    fixed.SetInputConnection(phantom.GetOutputPort(0))
    fixed.SetPeel(boxed)
    fixed.SetEmptyValue(scene.EMPTY_VALUE)
    fixed.Update()
    write(fixed.GetOutput(), os.path.join(folder, "deformed_box.vti"))
    # Aligned with the bone shell of the phantom's labels (port 1).
    aligned = peelaway.vtkPeelDeformFilter()
    aligned.SetInputConnection(phantom.GetOutputPort(0))
    aligned.SetFeatureMaskConnection(phantom.GetOutputPort(1))
    aligned.SetFeatureLabel(scene.FEATURE_LABEL)
    aligned.SetAlignmentToFeature()
    aligned.SetPeel(peel)
    aligned.SetEmptyValue(scene.EMPTY_VALUE)
    aligned.Update()
    write(aligned.GetOutput(), os.path.join(folder, "deformed_feature.vti"))
    write(phantom.GetOutput(0), os.path.join(folder, "phantom.vti"))
    write(template.GetOutput(), os.path.join(folder, "template.vti"))
    write(deform.GetOutput(), os.path.join(folder, "deformed.vti"))
    print("wrote", folder, "deformed extent", deform.GetOutput().GetExtent())
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
