#pragma once
// Test support: the small 2D tank at rest of testSolverHydrostatic, testSolverWalls and
// testSolverHydrostaticModels: water H = 0.2 m deep in a tank 0.4 m wide and 0.3 m high
// (a boxShell open at the top), spacing 0.01 m, g = 9.81 m/s^2 along -y, started from
// meniscusGen's hydrostatic state, Wendland C2, continuity density, artificial viscosity
// alpha 0.02, symplectic. Each test chooses what it varies (SmallTankScheme).

#include "support/TemporaryCase.hpp"

#include <Eigen/Core>

#include <string>

namespace meniscus::test {

struct SmallTank {
    static constexpr double rho0 = 1000;
    static constexpr double g = 9.81;
    static constexpr double spacing = 0.01;
    static constexpr double width = 0.4;
    static constexpr double depth = 0.2;  // H

    // Whether a fluid centre is strictly inside the walls' inner faces x = 0, x = width, y = 0.
    static bool holds(const Eigen::Vector3d& x) { return x.y() > 0 && x.x() > 0 && x.x() < width; }
    // Whether x is more than `margin` from the walls and from the free surface y = depth.
    static bool interior(const Eigen::Vector3d& x, double margin) {
        return x.x() >= margin && x.x() <= width - margin && x.y() >= margin && x.y() <= depth - margin;
    }
    // (p - rho0 g (H - y)) / (rho0 g H)
    static double pressureError(double pressure, const Eigen::Vector3d& x) {
        return (pressure - rho0 * g * (depth - x.y())) / (rho0 * g * depth);
    }
};

struct SmallTankScheme {
    double endTime = 1;
    double writeInterval = 0.1;
    double hOverDx = 1.5;
    std::string densityDiffusion = "molteniColagrossi";
    std::string walls{};  // the `walls` model; "" leaves the entry out (the default, generalizedWall)
    std::string pressureGradientCorrection{};  // "" leaves `pressureGradient` out (no correction)
    std::string equationOfState = "model tait; c0 auto; gamma 7;";  // the equationOfState { } body
    std::string neighbourListSkin{};  // "" leaves the entry out (the default skin)
};

inline void writeSmallTank(const TemporaryCase& tank, const SmallTankScheme& scheme) {
    tank.write("system/controlDict",
               "application meniscus;\nstartFrom latestTime;\nstartTime 0;\nstopAt endTime;\n"
               "endTime " + std::to_string(scheme.endTime) + ";\n"
               "deltaT 1e-5;\nadjustTimeStep yes;\nmaxDeltaT 1e-3;\nwriteControl adjustableRunTime;\n"
               "writeInterval " + std::to_string(scheme.writeInterval) + ";\n"
               "purgeWrite 0;\nwriteFormat binary;\nwritePrecision 8;\ntimeFormat general;\n"
               "timePrecision 6;\nrunTimeModifiable no;\n");
    tank.write("system/sphSchemes",
               "kernel wendlandC2;\nhOverDx " + std::to_string(scheme.hOverDx) + ";\ndensity continuity;\n"
               "densityDiffusion { model " + scheme.densityDiffusion + "; delta 0.1; }\n"
               "viscosity { model artificial; alpha 0.02; }\n" +
                   (scheme.walls.empty() ? std::string() : "walls { model " + scheme.walls + "; }\n") +
                   (scheme.pressureGradientCorrection.empty()
                        ? std::string()
                        : "pressureGradient { correction " + scheme.pressureGradientCorrection + "; }\n") +
                   "integrator symplectic;\ntimeStep { courant 0.2; force 0.25; viscous 0.125; }\n" +
                   (scheme.neighbourListSkin.empty() ? std::string()
                                                     : "neighbourListSkin " + scheme.neighbourListSkin + ";\n"));
    tank.write("constant/transportProperties",
               "rho0 1000;\nnu 1e-6;\nequationOfState { " + scheme.equationOfState + " }\n");
    tank.write("constant/g", "value (0 -9.81 0);\n");
    tank.write("system/particlesDict", R"(
dimensions 2; spacing 0.01;
regions
{
    water { kind fluid; shape box;      min (0 0 0); max (0.4 0.2 0); }
    tank  { kind wall;  shape boxShell; min (0 0 0); max (0.4 0.3 0); open (yMax); }
}
initialPressure hydrostatic;
)");
}

}  // namespace meniscus::test
