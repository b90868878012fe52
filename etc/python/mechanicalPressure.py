"""The mechanical pressure of a drop's particles: the pair virials of the solver's forces.

A static drop's Laplace jump is the pressure its pair forces transmit across a plane through
it. Per particle, that is the Irving & Kirkwood (1950) virial of the pairs it belongs to,
    p_i = (1 / (2 Dim V_i)) sum_j r_ij . F_ij,    V_i = m_i / rho_i,
with F_ij the force of j on i. Every force of the momentum equation is a pair force here
(src/sph/Interaction.hpp, src/sph/SurfaceTension.hpp), so each has its virial:
  * the pressure term, F_ij = -m_i m_j (p_i / rho_i^2 + p_j / rho_j^2) G_ij with G_ij = grad_i W_ij
    = F(r) r_ij, or (L_i + L_j) / 2 grad_i W_ij with the kernel-gradient correction. Its virial
    is the equation of state's p times -sum_j V_j r_ij . G_ij / Dim. With the correction that
    factor is 1 (the corrected gradient is exact for linear fields). Without it, it is the
    kernel's discrete first moment, 1 for the continuous kernel but 0.974 on a square lattice
    at hOverDx 1.3 in 2D. A drop whose p is much larger than its jump (akinci's internal
    pressure) therefore cannot be measured with p: the 2.6% is more than its whole jump;
  * akinci's cohesion, F_ij = -gamma m_i m_j K_ij C(r) r_ij / r;
  * Monaghan's artificial viscosity, F_ij = -m_i m_j Pi_ij grad_i W_ij for approaching pairs.
akinci's curvature term is left out: inside the drop (within R/2, where the jump is read)
the normals vanish, and its virial there was measured at 0.06 sigma / R at most (doc/validation.md,
session 12). The laminar viscosity of Morris et al. (1997) acts along u_ij, not r_ij: at
rest it carries no mean pressure.

The validate scripts of tutorials/surfaceTension/staticDroplet2D and staticDroplet3D use it.
Standard library only. A point is (position, rho, m, velocity), position and velocity tuples
of Dim (or 3) coordinates; `selected` are the indices whose pressure is wanted.
"""
import math


def wendland_c2_weight(r, h, dimensions):
    """F(r) = W'(r) / r of Wendland C2 (src/sph/Kernels.hpp), so that grad_i W_ij = F r_ij."""
    q = r / h
    if q >= 2 or r <= 0:
        return 0.0
    alpha = 7.0 / (4.0 * math.pi * h * h) if dimensions == 2 else 21.0 / (16.0 * math.pi * h ** 3)
    return -5.0 * alpha / h * q * (1 - 0.5 * q) ** 3 / r


def akinci_cohesion(r, hc, dimensions):
    """Akinci's cohesion kernel C(r) (src/sph/SurfaceTension.hpp, AkinciCohesionKernel)."""
    if r <= 0 or r > hc:
        return 0.0
    c = 32.0 / (math.pi * hc ** 9) if dimensions == 3 else 25280.0 / (627.0 * math.pi * hc ** 8)
    t = (hc - r) ** 3 * r ** 3
    return c * t if 2 * r > hc else c * (2 * t - hc ** 6 / 64.0)


class Neighbours:
    """The pairs within `support` of the points, found in cells of that size; each point's
    list is kept once found (the corrections and the virials ask for the same ones)."""

    def __init__(self, points, support, dimensions):
        self.points, self.support, self.dimensions = points, support, dimensions
        self.cells = {}
        for k, point in enumerate(points):
            self.cells.setdefault(self._cell(point[0]), []).append(k)
        offsets = [()]
        for _ in range(dimensions):
            offsets = [o + (d,) for o in offsets for d in (-1, 0, 1)]
        self.offsets = offsets
        self.found = {}

    def _cell(self, x):
        return tuple(int(math.floor(x[d] / self.support)) for d in range(self.dimensions))

    def of(self, i):
        """[(j, r_ij, |r_ij|^2)] for every j != i within the support."""
        if i in self.found:
            return self.found[i]
        xi = self.points[i][0]
        home = self._cell(xi)
        limit = self.support * self.support
        result = []
        for offset in self.offsets:
            for j in self.cells.get(tuple(c + o for c, o in zip(home, offset)), ()):
                if j == i:
                    continue
                xj = self.points[j][0]
                if self.dimensions == 2:
                    rij = (xi[0] - xj[0], xi[1] - xj[1])
                    r2 = rij[0] * rij[0] + rij[1] * rij[1]
                else:
                    rij = (xi[0] - xj[0], xi[1] - xj[1], xi[2] - xj[2])
                    r2 = rij[0] * rij[0] + rij[1] * rij[1] + rij[2] * rij[2]
                if r2 < limit:
                    result.append((j, rij, r2))
        self.found[i] = result
        return result


def _smallest_eigenvalue(m, dimensions):
    """The smallest eigenvalue of a symmetric 2x2 or 3x3 matrix (a list of rows)."""
    if dimensions == 2:
        return 0.5 * (m[0][0] + m[1][1]) - math.sqrt(0.25 * (m[0][0] - m[1][1]) ** 2 + m[0][1] ** 2)
    # Smith (1961): the eigenvalues of a symmetric 3x3 from the trace and the deviator.
    q = (m[0][0] + m[1][1] + m[2][2]) / 3.0
    off = m[0][1] ** 2 + m[0][2] ** 2 + m[1][2] ** 2
    p = math.sqrt((sum((m[k][k] - q) ** 2 for k in range(3)) + 2 * off) / 6.0)
    if p == 0:
        return q
    b = [[(m[r][c] - (q if r == c else 0.0)) / p for c in range(3)] for r in range(3)]
    det = (b[0][0] * (b[1][1] * b[2][2] - b[1][2] * b[2][1]) - b[0][1] * (b[1][0] * b[2][2] - b[1][2] * b[2][0])
           + b[0][2] * (b[1][0] * b[2][1] - b[1][1] * b[2][0]))
    phi = math.acos(max(-1.0, min(1.0, det / 2.0))) / 3.0
    return q + 2 * p * math.cos(phi + 2 * math.pi / 3.0)


def _inverse(m, dimensions):
    if dimensions == 2:
        det = m[0][0] * m[1][1] - m[0][1] * m[1][0]
        return [[m[1][1] / det, -m[0][1] / det], [-m[1][0] / det, m[0][0] / det]]
    cof = [[m[(r + 1) % 3][(c + 1) % 3] * m[(r + 2) % 3][(c + 2) % 3]
            - m[(r + 1) % 3][(c + 2) % 3] * m[(r + 2) % 3][(c + 1) % 3] for c in range(3)] for r in range(3)]
    det = sum(m[0][c] * cof[0][c] for c in range(3))
    return [[cof[c][r] / det for c in range(3)] for r in range(3)]


def kernel_gradient_corrections(points, h, dimensions, selected, neighbours=None):
    """L_i of src/sph/KernelCorrection.hpp for the selected points and their neighbours (what
    kernel_pair_virials needs), a dict: M_i = -sum_j F_ij V_j r_ij r_ij^T, L_i = I + s (M_i^-1 - I),
    s from M_i's smallest eigenvalue, 0 below 0.75, 1 above 0.9."""
    neighbours = neighbours or Neighbours(points, 2 * h, dimensions)
    needed = set(selected)
    for i in selected:
        needed.update(j for j, _, _ in neighbours.of(i))
    result = {}
    identity = [[1.0 if r == c else 0.0 for c in range(dimensions)] for r in range(dimensions)]
    for i in needed:
        moment = [[0.0] * dimensions for _ in range(dimensions)]
        for j, rij, r2 in neighbours.of(i):
            weight = -wendland_c2_weight(math.sqrt(r2), h, dimensions) * points[j][2] / points[j][1]
            for r in range(dimensions):
                for c in range(dimensions):
                    moment[r][c] += weight * rij[r] * rij[c]
        blend = min(1.0, max(0.0, (_smallest_eigenvalue(moment, dimensions) - 0.75) / (0.9 - 0.75)))
        if blend == 0:
            result[i] = identity
            continue
        inverse = _inverse(moment, dimensions)
        result[i] = [[identity[r][c] + blend * (inverse[r][c] - identity[r][c]) for c in range(dimensions)]
                     for r in range(dimensions)]
    return result


def kernel_pair_virials(points, pressures, selected, h, dimensions, c0=0.0, alpha=0.0, corrections=None,
                        neighbours=None):
    """The pressure term's virial p_p,i = -(rho_i / (2 Dim)) sum_j m_j (p_i / rho_i^2 + p_j / rho_j^2) r_ij . G_ij
    and the artificial viscosity's p_v,i = -(rho_i / (2 Dim)) sum_j m_j Pi_ij F_ij r_ij^2 (u_ij . r_ij < 0;
    Pi_ij = -alpha c0 mu_ij / rho_ij, mu_ij = h u_ij . r_ij / (r^2 + 0.01 h^2), on the plain gradient as
    in the solver) of the selected points; `corrections`: kernel_gradient_corrections' L_i, or None;
    `neighbours`: a Neighbours of support 2 h to share with it. Two dicts."""
    neighbours = neighbours or Neighbours(points, 2 * h, dimensions)
    eta2 = 0.01 * h * h
    pressure_virial, viscous_virial = {}, {}
    for i in selected:
        _, rhoi, _, ui = points[i]
        term_i = pressures[i] / (rhoi * rhoi)
        pressure_total = viscous_total = 0.0
        for j, rij, r2 in neighbours.of(i):
            _, rhoj, mj, uj = points[j]
            weight = wendland_c2_weight(math.sqrt(r2), h, dimensions)
            if corrections:
                li, lj = corrections[i], corrections[j]
                moment = weight * sum(rij[r] * 0.5 * sum((li[r][c] + lj[r][c]) * rij[c] for c in range(dimensions))
                                      for r in range(dimensions))
            else:
                moment = weight * r2
            pressure_total += mj * (term_i + pressures[j] / (rhoj * rhoj)) * moment
            if alpha > 0:
                u_dot_r = sum((ui[d] - uj[d]) * rij[d] for d in range(dimensions))
                if u_dot_r < 0:
                    mu = h * u_dot_r / (r2 + eta2)
                    viscous_total += mj * (-alpha * c0 * mu / (0.5 * (rhoi + rhoj))) * weight * r2
        pressure_virial[i] = -rhoi * pressure_total / (2 * dimensions)
        viscous_virial[i] = -rhoi * viscous_total / (2 * dimensions)
    return pressure_virial, viscous_virial


def cohesion_pressure(points, selected, gamma, hc, rho0, dimensions):
    """akinci's cohesion virial p_c,i = -(gamma rho_i / (2 Dim)) sum_j m_j K_ij C(r_ij) r_ij,
    K_ij = 2 rho0 / (rho_i + rho_j), for the selected points."""
    neighbours = Neighbours(points, hc, dimensions)
    result = {}
    for i in selected:
        rhoi = points[i][1]
        total = 0.0
        for j, _, r2 in neighbours.of(i):
            r = math.sqrt(r2)
            total += points[j][2] * 2 * rho0 / (rhoi + points[j][1]) * akinci_cohesion(r, hc, dimensions) * r
        result[i] = -gamma * rhoi * total / (2 * dimensions)
    return result


def _lattice(dimensions, spacing, extent, rho, velocity=None):
    """A square (cubic) lattice of side 2 extent + 1 particles, of density rho and mass
    rho spacing^Dim, the point i's velocity velocity(x) (default at rest)."""
    mass = rho * spacing ** dimensions
    coordinates = [k * spacing for k in range(-extent, extent + 1)]
    positions = [()]
    for _ in range(dimensions):
        positions = [p + (c,) for p in positions for c in coordinates]
    return [(x, rho, mass, velocity(x) if velocity else (0.0,) * dimensions) for x in positions]


def self_test():
    """Checks on lattices whose answers are known (ctest mechanicalPressure_selfTest):
      1. a uniform p with the kernel-gradient correction: the virial is p (the corrected
         moment is the identity), to 1e-12;
      2. uncorrected: p times the lattice's discrete moment, 0.9739 in 2D at hOverDx 1.3
         (tests/unit/testKernelCorrection's M = 0.974 I), in (0.95, 1) in 3D;
      3. the cohesion's virial against its continuum value -(gamma rho^2 / (2 Dim)) int C(r) r dV
         (2D: 2 pi r dr; 3D: 4 pi r^2 dr), within 3% at h_c = 2.6 dx;
      4. the viscous virial of a uniform compression u = -e x is positive and that of an
         expansion is 0 (Monaghan's term acts on approaching pairs only).
    Returns the failures' descriptions."""
    failures = []
    dx, rho, p = 1e-4, 1000.0, 250.0
    h = 1.3 * dx
    for dimensions, extent in ((2, 6), (3, 4)):
        points = _lattice(dimensions, dx, extent, rho)
        centre = len(points) // 2
        pressures = [p] * len(points)
        corrections = kernel_gradient_corrections(points, h, dimensions, [centre])
        corrected, _ = kernel_pair_virials(points, pressures, [centre], h, dimensions, corrections=corrections)
        if abs(corrected[centre] / p - 1) > 1e-12:
            failures.append("%dD corrected: %.15f p, not p" % (dimensions, corrected[centre] / p))
        plain, _ = kernel_pair_virials(points, pressures, [centre], h, dimensions)
        moment = plain[centre] / p
        if dimensions == 2 and abs(moment - 0.9739) > 1e-4:
            failures.append("2D uncorrected: %.5f p, not 0.9739 p" % moment)
        if dimensions == 3 and not 0.95 < moment < 1:
            failures.append("3D uncorrected: %.5f p, not in (0.95, 1)" % moment)
        gamma, hc = 2.0, 2 * h
        cohesion = cohesion_pressure(points, [centre], gamma, hc, rho, dimensions)[centre]
        steps = 20000
        integral = 0.0
        for k in range(steps):
            r = (k + 0.5) * hc / steps
            shell = 2 * math.pi * r if dimensions == 2 else 4 * math.pi * r * r
            integral += akinci_cohesion(r, hc, dimensions) * r * shell * hc / steps
        continuum = -gamma * rho * rho * integral / (2 * dimensions)
        if abs(cohesion / continuum - 1) > 0.03:
            failures.append("%dD cohesion: %.5g Pa against the continuum's %.5g Pa" % (dimensions, cohesion, continuum))
        for rate, positive in ((1.0, True), (-1.0, False)):
            moving = _lattice(dimensions, dx, extent, rho, lambda x: tuple(-rate * v for v in x))
            _, viscous = kernel_pair_virials(moving, pressures, [centre], h, dimensions, c0=20.0, alpha=0.1)
            if (viscous[centre] > 0) != positive or (not positive and viscous[centre] != 0):
                failures.append("%dD viscous virial %.5g Pa for %s" % (dimensions, viscous[centre],
                                                                        "compression" if positive else "expansion"))
    return failures


if __name__ == "__main__":
    import sys
    if sys.argv[1:] != ["-selfTest"]:
        sys.exit("usage: mechanicalPressure.py -selfTest (a module: the tutorials' validate scripts import it)")
    problems = self_test()
    for problem in problems:
        print("FAIL: " + problem)
    print("mechanicalPressure self-test: %s" % ("passed" if not problems else "%d failed" % len(problems)))
    sys.exit(1 if problems else 0)
