#pragma once
// Test support: a small 2D dam break (water 0.1 x 0.2 m in a tank 0.4 x 0.3 m, spacing
// 0.01 m: 200 fluid and 318 wall particles), written with a chosen scheme, and the largest
// difference between two of its states. Used by the restart and integrator tests.

#include "sph/Snapshot.hpp"
#include "support/TemporaryCase.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace meniscus::test {

constexpr double smallDamBreakSpacing = 0.01;

struct SmallDamBreakScheme {
    std::string viscosity;  // the sphSchemes viscosity entry
    double maxDeltaT;
    int sortInterval;
    std::string c0 = "20";  // m/s, or auto (AutoSoundSpeedIsKeptOnRestart tests auto)
    std::string integrator = "symplectic";
    std::string walls = "dynamic";
    std::string density = "continuity";
    std::string diffusion = "{ model molteniColagrossi; delta 0.1; }";
    std::string pressureGradientCorrection = "none";  // none | kernelGradient
    std::string neighbourListSkin{};  // "" leaves the entry out (the default skin)
};

inline void writeSmallDamBreak(const TemporaryCase& damBreak, double endTime, const SmallDamBreakScheme& scheme) {
    std::ostringstream controlDict;
    controlDict << "application meniscus;\nstartFrom latestTime;\nstartTime 0;\nstopAt endTime;\n"
                << "endTime " << endTime << ";\ndeltaT 1e-5;\nadjustTimeStep yes;\n"
                << "maxDeltaT " << scheme.maxDeltaT << ";\n"
                << "writeControl adjustableRunTime;\nwriteInterval 0.05;\npurgeWrite 0;\n"
                << "writeFormat binary;\nwritePrecision 8;\ntimeFormat general;\ntimePrecision 6;\n"
                << "runTimeModifiable no;\n";
    damBreak.write("system/controlDict", controlDict.str());
    damBreak.write("system/sphSchemes",
                   "kernel wendlandC2;\nhOverDx 1.3;\ndensity " + scheme.density + ";\n"
                   "densityDiffusion " + scheme.diffusion + "\n"
                   "viscosity " + scheme.viscosity + "\nwalls { model " + scheme.walls + "; }\n"
                   "integrator " + scheme.integrator + ";\n"
                   "timeStep { courant 0.2; force 0.25; viscous 0.125; }\n"
                   "sortInterval " + std::to_string(scheme.sortInterval) + ";\n"
                   "pressureGradient { correction " + scheme.pressureGradientCorrection + "; }\n" +
                   (scheme.neighbourListSkin.empty() ? std::string()
                                                     : "neighbourListSkin " + scheme.neighbourListSkin + ";\n"));
    damBreak.write("constant/transportProperties",
                   "rho0 1000;\nnu 1e-6;\nequationOfState { model tait; c0 " + scheme.c0 + "; gamma 7; }\n");
    damBreak.write("constant/g", "value (0 -9.81 0);\n");
    damBreak.write("system/particlesDict", R"(
dimensions 2;
spacing 0.01;
regions
{
    water { kind fluid; shape box;      min (0 0 0); max (0.1 0.2 0); }
    tank  { kind wall;  shape boxShell; min (0 0 0); max (0.4 0.3 0); open (yMax); }
}
initialPressure hydrostatic;
)");
}

struct Difference {
    double position = 0, velocity = 0, density = 0, pressure = 0;
};

// Each particle of `a` matched with the nearest particle of `b` (the runs differ by much
// less than a spacing, so the match is unambiguous); the largest differences.
inline Difference largestDifference(const Snapshot& a, const Snapshot& b) {
    Difference largest;
    for (std::size_t i = 0; i < a.size(); ++i) {
        std::size_t nearest = 0;
        double nearest2 = std::numeric_limits<double>::infinity();
        for (std::size_t j = 0; j < b.size(); ++j) {
            const double d2 = (a.position[i] - b.position[j]).squaredNorm();
            if (d2 < nearest2 && a.group[i] == b.group[j]) {
                nearest2 = d2;
                nearest = j;
            }
        }
        largest.position = std::max(largest.position, std::sqrt(nearest2));
        largest.velocity = std::max(largest.velocity, (a.velocity[i] - b.velocity[nearest]).norm());
        largest.density = std::max(largest.density, std::abs(a.density[i] - b.density[nearest]));
        largest.pressure = std::max(largest.pressure, std::abs(a.pressure[i] - b.pressure[nearest]));
    }
    return largest;
}

}  // namespace meniscus::test
