"""The scene the plugin tests share: a phantom and a peel, as plain values,
so that the VTK-side reference (Debian's VTK 9.1) and ParaView (its VTK
9.2) set up exactly the same filters."""

DIMENSIONS = [40, 36, 32]
TEMPLATE_RESOLUTION = [33, 33, 33]
PEEL = {
    "Angle": 120.0,
    "SurfacePoint": [19.5, 17.5, 29.0],
    "Normal": [0.2, 0.0, 1.0],
    "HalfExtents": [10.0, 8.0, 10.0],
    "Depth": 7.0,
}
VIEW_VECTOR = [0.3, -0.6, 0.74]
EMPTY_VALUE = 0.0
# The Fixed mode's box (as ParaView's box widget gives it).
BOX = {"BoxPosition": [8.0, 6.0, 14.0], "BoxRotation": [0.0, 10.0, 30.0],
       "BoxScale": [24.0, 20.0, 22.0]}
# The feature for feature-aligned peels: the phantom's bone shell.
FEATURE_LABEL = 4
