"""View-dependent peel orientation over camera orbits (docs/DESIGN.md §3.4.1).

A peel sits on the phantom's outer ellipsoid with its analytic outward
normal. The camera orbits it and, at every step, the peel is oriented for the
renderer's active camera and the volume's prop matrix exactly as a render
does (vtkPeelVolumeMapper.OrientPeel; no render is needed). Each template
matrix M is checked for

  (a) finite entries and the frame of section 3.4: columns sx x, sy y, sz z,
      centre p0 - d n, z = n, y = z cross x, x perpendicular to n, and x equal
      to an independent evaluation of section 3.4 in the volume's data space
      (x = t/|t|, t = v - (v.n)n; the previous x re-projected where |t| is
      tiny);
  (b) continuity: where the view runs along the normal, x stays the previous
      one (no flip); elsewhere the angle between successive x is bounded (see
      step_bound below);
  (c) for a peel at 120 degrees, the sight line from the opening's floor
      centre u = (0.5, 0, 0) to the eye (parallel projection: along the view
      vector) never passes through the rotated flap: q is flap material iff
      R^-1 M^-1 q lies in F = { u in the box : u.x > 0, u.z > 0 };
  (d) views exactly along the normal (camera at p0 + k n) give finite
      matrices and keep the previous x.

Orbits (each run with an identity prop matrix and again with a translated,
rotated, sheared and non-uniformly scaled volume, camera in world space):

  meridian  perspective, 360 degrees in 5 degree steps on a circle in the
            plane spanned by n and a tangent w, centred on the normal line
            inside the phantom: the eye passes exactly over the normal twice
            (above the surface, and behind the phantom), approaching the two
            crossings from opposite sides, so the kept x differs between
            them (a fixed fallback axis cannot pass both).
  tilted    perspective, 360 degrees in 5 degree steps around the phantom
            centre, in a plane tilted 25 degrees from the meridian plane: x
            turns continuously, passing close to (not over) the normal.
  parallel  parallel projection, 33 steps of 5 degrees (-80 to 80 degrees
            from the normal) through the normal,
            with the camera position offset sideways so that the direction
            to the eye and the direction of projection disagree.

Bound for (b). x is the azimuth of the view vector v around n (seen from
p0). On the unit sphere |dv|^2 = dbeta^2 + sin^2(beta) dphi^2, so a step of
geodesic length ds changes the azimuth by at most ds / sin(beta_low), where
beta_low = min(beta'_1, beta'_2) - ds/2 is a lower bound of the distance of
the step's geodesic to the normal line (beta' = acos|v.n|; every point of the
geodesic lies within ds/2 of an endpoint). Where beta_low >= 30 degrees this
is at most 2 ds: the "twice the step angle" bound. Where beta_low <= 0 the
step crosses the normal line and x reverses by definition (the eye moved to
the other side, the flap must fold the other way): such steps are checked by
the exact comparison of (a) and reported, the crossing step itself must keep
x.
"""

import math

import numpy as np
from vtkmodules.test import Testing
from vtkmodules.vtkCommonMath import vtkMatrix4x4
from vtkmodules.vtkRenderingCore import vtkRenderer, vtkVolume

import peelaway

STEP = 5.0  # degrees, orbit step
TOLERANCE = 1e-6  # |t| below which the view runs along the normal (vtkPeelMath.h)
ANGLE = 120.0  # peel angle for the flap check
HALF_EXTENTS = np.array([9.0, 8.0, 8.0])
DEPTH = 6.0


def unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


def angle_between(a, b):
    return math.acos(max(-1.0, min(1.0, float(np.dot(unit(a), unit(b))))))


def to_numpy(matrix):
    return np.array([[matrix.GetElement(r, c) for c in range(4)] for r in range(4)])


def reference_x(view, normal, previous):
    """Section 3.4, independently: x = t/|t|, else the previous x re-projected."""
    t = view - np.dot(view, normal) * normal
    if np.linalg.norm(t) > TOLERANCE:
        return unit(t), False
    if previous is None:
        return None, True
    t = previous - np.dot(previous, normal) * normal
    return unit(t), True


def inverse_rotate(u, degrees):
    """R^-1 about the hinge (template y axis), rows of u are points."""
    phi = math.radians(degrees)
    c, s = math.cos(phi), math.sin(phi)
    return np.stack([u[:, 0] * c + u[:, 2] * s, u[:, 1], -u[:, 0] * s + u[:, 2] * c], axis=1)


def flap_sight_line(m, eye=None, direction=None, degrees=ANGLE, samples=4000):
    """Samples the sight line from the opening's floor centre u = (0.5, 0, 0)
    toward the eye (a data point) or along a data direction (parallel
    projection), in template space, up to the eye or until it is 2.5 template
    units from the hinge (the rotated flap lies within sqrt(2) of it).
    Returns (number of samples in flap material, minimum distance in template
    units from the sight line to the rotated flap, whether the eye is above
    the cut plane so that the floor faces it)."""
    inverse = np.linalg.inv(m)
    start = np.array([0.5, 0.0, 0.0])
    if eye is not None:
        d = (inverse @ np.append(eye, 1.0))[:3] - start
        limit = 1.0
    else:
        d = (inverse[:3, :3] @ direction)
        limit = np.inf
    # The parameter where |start + s d| reaches 2.5.
    a, b, c = np.dot(d, d), 2.0 * np.dot(start, d), np.dot(start, start) - 2.5**2
    s_out = (-b + math.sqrt(b * b - 4 * a * c)) / (2 * a)
    s_end = min(limit, s_out)
    s = np.linspace(0.0, s_end, samples)[1:]  # the floor centre itself is on the cut plane
    u = start[None, :] + s[:, None] * d[None, :]
    src = inverse_rotate(u, degrees)
    in_box = np.all(np.abs(src) <= 1.0, axis=1)
    in_flap = in_box & (src[:, 0] > 0.0) & (src[:, 2] > 0.0)
    lo = np.array([0.0, -1.0, 0.0])
    hi = np.array([1.0, 1.0, 1.0])
    excess = np.maximum(0.0, np.maximum(lo - src, src - hi))
    clearance = float(np.min(np.linalg.norm(excess, axis=1)))
    return int(np.count_nonzero(in_flap)), clearance, bool(d[2] > 0.0)


def perpendicular(v):
    v = unit(v)
    e = np.eye(3)[int(np.argmin(np.abs(v)))]
    return unit(e - np.dot(e, v) * v)


class Scene:
    def __init__(self, prop_matrix=None):
        self.phantom = peelaway.vtkPeelPhantomSource()
        self.phantom.SetDimensions(48, 48, 48)
        self.phantom.Update()
        center, axes = [0.0] * 3, [0.0] * 3
        self.phantom.GetOuterEllipsoid(center, axes)
        self.center = np.array(center)
        self.axes = np.array(axes)
        # A point of the outer ellipsoid off its axes, with its analytic
        # outward normal normalize((p - c) / a^2).
        polar, azimuth = math.radians(50.0), math.radians(30.0)
        d = np.array([math.sin(polar) * math.cos(azimuth), math.sin(polar) * math.sin(azimuth),
                      math.cos(polar)])
        self.p0 = self.center + self.axes * d
        self.normal = unit((self.p0 - self.center) / self.axes**2)
        radius = np.linalg.norm((self.p0 - self.center) / self.axes)
        assert abs(radius - 1.0) < 1e-12, "p0 lies on the outer ellipsoid"

        self.mapper = peelaway.vtkPeelVolumeMapper()
        self.mapper.SetInputConnection(self.phantom.GetOutputPort(0))
        self.volume = vtkVolume()
        self.volume.SetMapper(self.mapper)
        if prop_matrix is not None:
            self.volume.SetPosition(30.0, -20.0, 5.0)
            self.volume.SetOrientation(20.0, -35.0, 60.0)
            user = vtkMatrix4x4()
            for r in range(4):
                for c in range(4):
                    user.SetElement(r, c, prop_matrix[r][c])
            self.volume.SetUserMatrix(user)
        self.prop = to_numpy(self.volume.GetMatrix())
        self.renderer = vtkRenderer()
        self.renderer.AddVolume(self.volume)
        self.camera = self.renderer.GetActiveCamera()
        self.new_peel()

    def new_peel(self):
        self.peel = peelaway.vtkPeel()
        self.peel.SetSurfacePoint(*self.p0)
        self.peel.SetNormal(*self.normal)
        self.peel.SetHalfExtents(*HALF_EXTENTS)
        self.peel.SetDepth(DEPTH)
        self.peel.SetAngle(ANGLE)
        self.mapper.SetPeel(self.peel)
        return self.peel

    def world(self, p):
        return (self.prop @ np.append(p, 1.0))[:3]

    def world_direction(self, v):
        return self.prop[:3, :3] @ v

    def orient(self, eye, focal, parallel):
        """Sets the camera (given in data space) in world space and orients
        the peel; returns the matrix (numpy)."""
        eye_w, focal_w = self.world(eye), self.world(focal)
        self.camera.SetParallelProjection(1 if parallel else 0)
        self.camera.SetPosition(*eye_w)
        self.camera.SetFocalPoint(*focal_w)
        self.camera.SetViewUp(*perpendicular(focal_w - eye_w))
        ok = peelaway.vtkPeelVolumeMapper.OrientPeel(self.peel, self.renderer, self.volume)
        return ok, to_numpy(self.peel.GetTemplateMatrix())


class Record:
    def __init__(self):
        self.steps = 0
        self.max_step_angle = 0.0  # over steps that do not cross the normal line
        self.max_ratio = 0.0  # step angle / ds, same steps
        self.max_far_ratio = 0.0  # same, where beta_low >= 30 degrees
        self.crossings = 0
        self.reversals = 0
        self.flap_checked = 0
        self.floor_facing = 0
        self.min_clearance = math.inf
        self.flipped_hits = 0
        self.min_beta = math.inf
        self.failures = []

    def fail(self, message):
        self.failures.append(message)


def check_frame(scene, m, x_expected, rec, label):
    """(a): finite, the frame of section 3.4, x as the reference says."""
    if not np.all(np.isfinite(m)):
        rec.fail("%s: non-finite template matrix %s" % (label, m.tolist()))
        return None
    if np.max(np.abs(m[3] - [0, 0, 0, 1])) > 0:
        rec.fail("%s: last row %s" % (label, m[3].tolist()))
    cols = [m[:3, i] for i in range(4)]
    lengths = [np.linalg.norm(cols[i]) for i in range(3)]
    if np.max(np.abs(np.array(lengths) - HALF_EXTENTS)) > 1e-9:
        rec.fail("%s: column lengths %s, half extents %s" % (label, lengths, HALF_EXTENTS))
    x = cols[0] / lengths[0]
    y = cols[1] / lengths[1]
    z = cols[2] / lengths[2]
    if np.max(np.abs(z - scene.normal)) > 1e-9:
        rec.fail("%s: z %s is not the normal %s" % (label, z, scene.normal))
    if abs(np.dot(x, scene.normal)) > 1e-9:
        rec.fail("%s: x not perpendicular to n (x.n = %g)" % (label, np.dot(x, scene.normal)))
    if np.max(np.abs(y - np.cross(z, x))) > 1e-9:
        rec.fail("%s: y is not z cross x" % label)
    centre = scene.p0 - DEPTH * scene.normal
    if np.max(np.abs(cols[3] - centre)) > 1e-9:
        rec.fail("%s: centre %s, expected p0 - d n = %s" % (label, cols[3], centre))
    if x_expected is not None and np.max(np.abs(x - x_expected)) > 1e-9:
        rec.fail("%s: x = %s, section 3.4 gives %s (angle %.4f deg)"
                 % (label, np.round(x, 6).tolist(), np.round(x_expected, 6).tolist(),
                    math.degrees(angle_between(x, x_expected))))
    return x


def run_orbit(scene, views, rec, label):
    """views: list of (eye, focal, parallel) in data space. A fresh peel, so
    that the reference and the peel start with the same (empty) history."""
    scene.new_peel()
    previous_x = None  # the peel's x after the previous step
    previous_ref = None  # the reference's history
    previous_view = None
    for i, (eye, focal, parallel) in enumerate(views):
        tag = "%s step %d" % (label, i)
        view = unit(focal - eye) * -1.0 if parallel else unit(eye - scene.p0)
        x_ref, along = reference_x(view, scene.normal, previous_ref)
        ok, m = scene.orient(eye, focal, parallel)
        rec.steps += 1
        if not ok:
            rec.fail("%s: OrientPeel returned false" % tag)
        x = check_frame(scene, m, x_ref, rec, tag)
        if x is None:
            previous_x = None
            continue
        if not along and np.dot(x, view) <= 0.0:
            rec.fail("%s: x points away from the eye (x.v = %g)" % (tag, np.dot(x, view)))
        beta = math.acos(min(1.0, abs(float(np.dot(view, scene.normal)))))
        rec.min_beta = min(rec.min_beta, beta)
        # (b) continuity.
        if previous_x is not None:
            step_angle = angle_between(previous_x, x)
            if along:
                rec.crossings += 1
                if np.dot(previous_x, x) <= 0.0 or step_angle > 1e-7:
                    rec.fail("%s: view along the normal changed x by %.6f deg (dot %.6f);"
                             " the previous x must be kept" % (tag, math.degrees(step_angle),
                                                               np.dot(previous_x, x)))
            else:
                ds = angle_between(previous_view, view)
                beta_prev = math.acos(min(1.0, abs(float(np.dot(previous_view, scene.normal)))))
                beta_low = min(beta, beta_prev) - 0.5 * ds
                if beta_low <= 0.0 or ds == 0.0:
                    # The step crosses (or starts on) the normal line.
                    if step_angle > math.radians(90.0):
                        rec.reversals += 1
                else:
                    bound = min(math.pi, ds / math.sin(beta_low)) + 1e-9
                    rec.max_step_angle = max(rec.max_step_angle, step_angle)
                    rec.max_ratio = max(rec.max_ratio, step_angle / ds)
                    if beta_low >= math.radians(30.0):
                        rec.max_far_ratio = max(rec.max_far_ratio, step_angle / ds)
                        if step_angle > 2.0 * ds + 1e-9:
                            rec.fail("%s: x turned %.4f deg for a view step of %.4f deg (> 2x)"
                                     % (tag, math.degrees(step_angle), math.degrees(ds)))
                    if step_angle > bound:
                        rec.fail("%s: x turned %.4f deg, bound ds/sin(beta_low) = %.4f deg"
                                 % (tag, math.degrees(step_angle), math.degrees(bound)))
        # (c) the flap never covers the opening.
        if parallel:
            hits, clearance, facing = flap_sight_line(m, direction=view)
        else:
            hits, clearance, facing = flap_sight_line(m, eye=eye)
        rec.flap_checked += 1
        rec.floor_facing += 1 if facing else 0
        rec.min_clearance = min(rec.min_clearance, clearance)
        if hits:
            rec.fail("%s: the sight line from the opening's floor to the eye passes through"
                     " the flap (%d samples, eye above cut plane: %s)" % (tag, hits, facing))
        # The check has teeth: the same frame with x (and y) reversed folds
        # the flap toward the eye and must cover the floor for low views.
        flipped = m.copy()
        flipped[:3, 0] *= -1.0
        flipped[:3, 1] *= -1.0
        if parallel:
            fh, _, _ = flap_sight_line(flipped, direction=view)
        else:
            fh, _, _ = flap_sight_line(flipped, eye=eye)
        rec.flipped_hits += 1 if fh else 0

        previous_x = x
        previous_ref = x_ref if x_ref is not None else x
        previous_view = view


def meridian_views(scene, radius=150.0):
    """360 degrees in the plane of n and a tangent w, centred on the normal
    line below p0 (the point of it closest to the phantom centre); starts
    one step past the top so that both crossings have a history, and ends
    one step past the top again (5 to 365 degrees, 73 steps)."""
    n = scene.normal
    w = perpendicular(n)
    q = scene.p0 + np.dot(scene.center - scene.p0, n) * n
    views = []
    for k in range(1, 74):
        theta = math.radians(STEP * k)
        if k == 36:
            eye = q - radius * n  # exactly behind, over the normal line
        elif k == 72:
            eye = q + radius * n  # exactly above
        else:
            eye = q + radius * (math.cos(theta) * n + math.sin(theta) * w)
        views.append((eye, scene.center, False))
    return views


def tilted_views(scene, radius=150.0):
    n = scene.normal
    w = perpendicular(n)
    e2 = np.cross(n, w)
    tilt = math.radians(25.0)
    a = math.cos(tilt) * n + math.sin(tilt) * e2
    views = []
    for k in range(0, 73):
        theta = math.radians(STEP * k)
        eye = scene.center + radius * (math.cos(theta) * a + math.sin(theta) * w)
        views.append((eye, scene.center, False))
    return views


def parallel_views(scene, distance=150.0, offset=60.0):
    n = scene.normal
    w = perpendicular(n)
    e2 = np.cross(n, w)
    views = []
    for k in range(-16, 17):
        theta = math.radians(STEP * k)
        toward = n if k == 0 else math.cos(theta) * n + math.sin(theta) * w
        eye = scene.p0 + distance * toward + offset * e2
        views.append((eye, eye - distance * toward, True))
    return views


def along_normal_checks(scene, rec, label):
    """(d): a fresh peel seen along the normal, then views along the normal
    at several distances after a generic view, perspective and parallel."""
    n = scene.normal
    scene.new_peel()
    ok, m = scene.orient(scene.p0 + 150.0 * n, scene.p0, False)
    x = check_frame(scene, m, None, rec, "%s fresh along-normal" % label)
    if not ok:
        rec.fail("%s fresh along-normal: OrientPeel returned false" % label)
    rec.steps += 1
    for parallel in (False, True):
        for focal_name in ("p0", "centre"):
            scene.new_peel()
            w = perpendicular(n)
            eye0 = scene.p0 + 100.0 * unit(n + 0.7 * w)
            ok, m = scene.orient(eye0, scene.p0 if parallel or focal_name == "p0"
                                 else scene.center, parallel)
            x0 = check_frame(scene, m, unit(w), rec, "%s generic view" % label)
            for k in (1.0, 10.0, 150.0, 1e4):
                eye = scene.p0 + k * n
                focal = scene.p0 if (parallel or focal_name == "p0") else scene.center
                tag = "%s along normal k=%g %s focal=%s" % (
                    label, k, "parallel" if parallel else "perspective", focal_name)
                ok, m = scene.orient(eye, focal, parallel)
                rec.steps += 1
                if not ok:
                    rec.fail("%s: OrientPeel returned false" % tag)
                x = check_frame(scene, m, x0, rec, tag)
                if x is not None and x0 is not None:
                    rec.crossings += 1
                    if np.dot(x, x0) <= 0.0:
                        rec.fail("%s: x flipped (dot %g)" % (tag, np.dot(x, x0)))
                if x is not None:
                    if parallel:
                        hits, clearance, facing = flap_sight_line(m, direction=n)
                    else:
                        hits, clearance, facing = flap_sight_line(m, eye=eye)
                    rec.flap_checked += 1
                    rec.floor_facing += 1 if facing else 0
                    rec.min_clearance = min(rec.min_clearance, clearance)
                    if hits:
                        rec.fail("%s: the flap covers the opening's floor (%d samples)"
                                 % (tag, hits))


class TestPeelOrientation(Testing.vtkTest):
    def testOrbits(self):
        user = [[1.2, 0.1, 0.0, 3.0], [0.0, 0.8, 0.0, -4.0], [0.0, 0.2, 1.5, 2.0],
                [0.0, 0.0, 0.0, 1.0]]
        summary = []
        all_failures = []
        for pass_name, prop_matrix in (("identity prop", None), ("moved/sheared prop", user)):
            scene = Scene(prop_matrix)
            if prop_matrix is not None:
                self.assertGreater(np.max(np.abs(scene.prop - np.eye(4))), 1.0,
                                   "the second pass has a non-identity prop matrix")
            for orbit_name, views in (("meridian", meridian_views(scene)),
                                      ("tilted", tilted_views(scene)),
                                      ("parallel", parallel_views(scene))):
                rec = Record()
                run_orbit(scene, views, rec, "%s/%s" % (pass_name, orbit_name))
                summary.append((pass_name, orbit_name, rec))
                all_failures += rec.failures
            rec = Record()
            along_normal_checks(scene, rec, "%s/along-normal" % pass_name)
            summary.append((pass_name, "along-normal", rec))
            all_failures += rec.failures

            # The parallel orbit discriminates: the perspective formula (toward
            # the eye) would give another x there.
            pv = parallel_views(scene)
            eye, focal, _ = pv[1]
            t = unit(eye - scene.p0)
            t = unit(t - np.dot(t, scene.normal) * scene.normal)
            v = unit(eye - focal)
            s = unit(v - np.dot(v, scene.normal) * scene.normal)
            self.assertGreater(math.degrees(angle_between(t, s)), 10.0)

        print("TestPeelOrientation: peel p0 on the outer ellipsoid, half extents %s, depth %g,"
              " angle %g, orbit step %g deg" % (HALF_EXTENTS.tolist(), DEPTH, ANGLE, STEP))
        total = 0
        for pass_name, orbit_name, rec in summary:
            total += rec.steps
            print("  %-18s %-12s steps %3d  crossings kept %2d  reversals after crossing %d"
                  "  max x step %6.3f deg  max x/view step %5.3f (beta_low>=30: %5.3f)"
                  "  closest view to normal %7.4f deg  flap checks %3d (floor facing %3d)"
                  "  min clearance %.4f  flipped frame would hit in %d  failures %d"
                  % (pass_name, orbit_name, rec.steps, rec.crossings, rec.reversals,
                     math.degrees(rec.max_step_angle), rec.max_ratio, rec.max_far_ratio,
                     math.degrees(rec.min_beta) if rec.min_beta < math.inf else float("nan"),
                     rec.flap_checked, rec.floor_facing,
                     rec.min_clearance if rec.min_clearance < math.inf else float("nan"),
                     rec.flipped_hits, len(rec.failures)))
        print("  total orientations checked: %d, failures: %d" % (total, len(all_failures)))
        for f in all_failures[:40]:
            print("  FAIL " + f)
        # Each orbit exercises what it is meant to.
        by = {(p, o): r for p, o, r in summary}
        for p in ("identity prop", "moved/sheared prop"):
            self.assertEqual(by[(p, "meridian")].crossings, 2, "meridian passes the normal twice")
            self.assertEqual(by[(p, "meridian")].steps, 73, "360 degrees in 5 degree steps")
            self.assertEqual(by[(p, "meridian")].reversals, 2, "x reverses after each crossing")
            self.assertEqual(by[(p, "tilted")].steps, 73)
            self.assertGreaterEqual(by[(p, "parallel")].crossings, 1)
            self.assertGreater(by[(p, "tilted")].max_far_ratio, 0.0, "x turns on the tilted orbit")
            for o in ("meridian", "tilted", "parallel"):
                self.assertGreater(by[(p, o)].flipped_hits, 0,
                                   "the flap check would catch a reversed frame on %s" % o)
        self.assertEqual(all_failures, [], "%d orientation failures" % len(all_failures))


if __name__ == "__main__":
    Testing.main([(TestPeelOrientation, "test")])
