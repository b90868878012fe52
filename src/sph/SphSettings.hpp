#pragma once
// The numerical scheme and the physical properties of a run, read and validated from
// system/sphSchemes, constant/transportProperties and constant/g (DESIGN.md).

#include "core/Dictionary.hpp"
#include "sph/EquationOfState.hpp"

#include <Eigen/Core>

#include <filesystem>
#include <string>

namespace meniscus {

struct SchemeSettings {
    std::string kernel = "wendlandC2";       // cubicSpline | quinticSpline | wendlandC2 | wendlandC4
    double hOverDx = 1.3;                    // h = hOverDx * spacing
    std::string density = "continuity";      // continuity | summation
    std::string densityDiffusion = "none";   // none | molteniColagrossi | antuono | fourtakas
    double densityDiffusionDelta = 0.1;
    std::string viscosity = "artificial";    // none | artificial | laminar (Morris 1997, nu)
    double artificialAlpha = 0.02;
    // The pair form of the laminar term (Interaction.hpp): morris (Morris 1997, eq. 8, with
    // 0.01 h^2 in the denominator) | unregularised (the same sum with F_ij = W'(r)/r as it is).
    std::string laminarForm = "morris";
    std::string walls = "generalizedWall";   // generalizedWall (Adami 2012) | dynamic (Crespo 2007)
    std::string integrator = "symplectic";   // symplectic | euler | rk2 | predictorCorrector
    double courant = 0.2;                    // deltaT <= courant h / (c0 + |u|max)
    double force = 0.25;                     // deltaT <= force sqrt(h / |a|max)
    double viscous = 0.125;                  // deltaT <= viscous h^2 / nu
    double capillary = 0.25;                 // deltaT <= capillary sqrt(rho0 h^3 / (2 pi sigma))
    int sortInterval = 20;                   // steps between re-orderings of particles by cell
    // The neighbour list's skin, a fraction of the kernel support: the list is searched
    // within support (1 + skin) and kept over the steps while no particle has moved more
    // than half the skin (a Verlet list; Solver.cpp, rebuildNeighbours). 0: searched every step.
    double neighbourListSkin = 0.05;
    std::string shifting = "none";           // none | sun (Sun et al. 2017, sph/ParticleShifting.hpp)
    double shiftingMach = 0.1;               // the flow's reference Mach number U / c0
    bool shiftingFreeSurface = false;        // Sun et al.'s free-surface treatment (tangential shifts near it)
    // The pressure term's kernel gradient: none | kernelGradient (Bonet & Lok 1999, the
    // correction of sph/KernelCorrection.hpp).
    std::string pressureGradientCorrection = "none";
    // A fluid particle outside the bounds of constant/domain (periodic axes aside): removed
    // and counted in the log (remove, as DualSPHysics excludes its particles), or the run
    // stops with a FATAL ERROR after writing the last good state (stop). doc/robustness.md.
    std::string leavingParticles = "remove";  // remove | stop
    SourceLocation leavingParticlesWhere;     // its line in system/sphSchemes (the stop error names it)
};

struct TransportSettings {
    double rho0 = 1000;
    double nu = 0;
    std::string equationOfState = "tait";  // tait | linear | idealGas (sph/EquationOfState.hpp)
    bool autoSoundSpeed = true;
    double c0 = 0;              // when not auto
    double gamma = 7;
    double expectedSpeed = 0;   // optional: the largest speed the user expects (for c0 auto)
};

// The equation of state of the transport settings with the sound speed c0 (given or chosen
// by c0 auto, sph/SoundSpeed.hpp).
EquationOfState equationOfStateFor(const TransportSettings& transport, double c0);

SchemeSettings readSchemeSettings(const Dictionary& dict);
TransportSettings readTransportSettings(const Dictionary& dict);
Eigen::Vector3d readGravity(const Dictionary& dict);  // constant/g: `value (0 -9.81 0);`
// constant/bodyForce: `value (2e-4 0 0);`, an acceleration of the fluid besides gravity (m/s^2).
Eigen::Vector3d readBodyForce(const Dictionary& dict);

struct CaseSettings {
    SchemeSettings scheme;
    TransportSettings transport;
    Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
    Eigen::Vector3d bodyForce = Eigen::Vector3d::Zero();  // constant/bodyForce, optional
};

// Reads the files of a case (constant/g and constant/bodyForce may be absent: none).
CaseSettings readCaseSettings(const std::filesystem::path& caseDir);

}  // namespace meniscus
