"""The PeelAway ParaView plugin in pvpython: it loads, its
sources and the Peel Deform filter run on the phantom, view-dependent,
aligned with a feature of its labels and placed by a box (the box widget's
properties), and their outputs equal what
PeelAway's VTK build computes (peelaway_reference.py) value for value.

    pvpython TestPeelAwayPlugin.py <PeelAway.so> <reference folder>
"""

import sys

from paraview import servermanager
from paraview.simple import LoadPlugin, OutputPort
from vtkmodules.vtkIOXML import vtkXMLImageDataReader
from vtkmodules.util.numpy_support import vtk_to_numpy

import peelaway_plugin_scene as scene


def read(path):
    reader = vtkXMLImageDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def compare(what, got, expected):
    """Number of failures: extents and values must be equal."""
    if tuple(got.GetExtent()) != tuple(expected.GetExtent()):
        print(f"FAILED: {what}: extent {got.GetExtent()} against {expected.GetExtent()}")
        return 1
    a = vtk_to_numpy(got.GetPointData().GetScalars())
    b = vtk_to_numpy(expected.GetPointData().GetScalars())
    if a.shape != b.shape:
        print(f"FAILED: {what}: {a.shape} values against {b.shape}")
        return 1
    differing = int((a != b).sum())
    print(f"{what}: {a.size} values, {differing} differ from the VTK build's, extent "
          f"{got.GetExtent()}")
    if differing:
        print(f"FAILED: {what}: max difference {abs(a.astype(float) - b).max()}")
        return 1
    return 0


def main(plugin, folder):
    LoadPlugin(plugin, remote=False, ns=globals())
    names = globals()
    phantom = names["PeelPhantom"](Dimensions=scene.DIMENSIONS)
    template = names["PeelTemplate"](Resolution=scene.TEMPLATE_RESOLUTION,
                                      Angle=scene.PEEL["Angle"])
    deform = names["PeelDeform"](Input=phantom)
    for name, value in scene.PEEL.items():
        setattr(deform.Peel, name, value)
    deform.Peel.TemplateResolution = scene.TEMPLATE_RESOLUTION
    deform.ViewVector = scene.VIEW_VECTOR
    deform.EmptyValue = scene.EMPTY_VALUE
    failures = 0
    for what, proxy, file in (("phantom", phantom, "phantom.vti"),
                              ("template", template, "template.vti"),
                              ("deformed phantom", deform, "deformed.vti")):
        proxy.UpdatePipeline()
        failures += compare(what, servermanager.Fetch(proxy), read(f"{folder}/{file}"))
    # Aligned with a feature of the phantom's labels (its second port).
    aligned = names["PeelDeform"](Input=OutputPort(phantom, 0),
                                  FeatureMask=OutputPort(phantom, 1))
    for name, value in scene.PEEL.items():
        setattr(aligned.Peel, name, value)
    aligned.Peel.TemplateResolution = scene.TEMPLATE_RESOLUTION
    aligned.ViewVector = scene.VIEW_VECTOR
    aligned.EmptyValue = scene.EMPTY_VALUE
    aligned.FeatureLabel = scene.FEATURE_LABEL
    aligned.Alignment = "Feature"
    aligned.UpdatePipeline()
    failures += compare("deformed phantom, feature-aligned", servermanager.Fetch(aligned),
                        read(f"{folder}/deformed_feature.vti"))
    plain = vtk_to_numpy(read(f"{folder}/deformed.vti").GetPointData().GetScalars())
    feature = vtk_to_numpy(servermanager.Fetch(aligned).GetPointData().GetScalars())
    changed = int((plain != feature).sum()) if plain.shape == feature.shape else -1
    print(f"feature alignment changes {changed} values")
    if changed <= 0:
        print("FAILED: the feature alignment does not reach the filter")
        failures += 1
    # Fixed mode, placed by the box (the box widget's properties).
    boxed = names["PeelDeform"](Input=phantom)
    boxed.Peel.Angle = scene.PEEL["Angle"]
    boxed.Peel.TemplateResolution = scene.TEMPLATE_RESOLUTION
    boxed.Peel.OrientationMode = "Fixed (box)"
    for name, value in scene.BOX.items():
        setattr(boxed.Peel, name, value)
    boxed.EmptyValue = scene.EMPTY_VALUE
    boxed.UpdatePipeline()
    failures += compare("deformed phantom, fixed box", servermanager.Fetch(boxed),
                        read(f"{folder}/deformed_box.vti"))
    # The box widget's property group, as the GUI's pqBoxPropertyWidget
    # reads it: InteractiveBox with Position, Rotation and Scale.
    peel_proxy = boxed.Peel.SMProxy
    groups = [peel_proxy.GetPropertyGroup(i) for i in range(peel_proxy.GetNumberOfPropertyGroups())]
    box = [g for g in groups if g.GetPanelWidget() == "InteractiveBox"]
    functions = {}
    if box:
        for i in range(box[0].GetNumberOfProperties()):
            functions[box[0].GetFunction(box[0].GetProperty(i))] = \
                peel_proxy.GetPropertyName(box[0].GetProperty(i))
    print(f"box widget group: {functions}")
    if functions != {"Position": "BoxPosition", "Rotation": "BoxRotation", "Scale": "BoxScale"}:
        print("FAILED: the peel's InteractiveBox group does not link Position, Rotation, Scale")
        failures += 1
    # The properties reach the filter: another angle, another output.
    deform.Peel.Angle = 60.0
    deform.UpdatePipeline()
    other = vtk_to_numpy(servermanager.Fetch(deform).GetPointData().GetScalars())
    same = vtk_to_numpy(read(f"{folder}/deformed.vti").GetPointData().GetScalars())
    if other.shape == same.shape and (other == same).all():
        print("FAILED: the peel's angle does not reach the filter")
        failures += 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
