// The equations of state (sph/EquationOfState.hpp): pressure and density invert each other
// for every model, dp/drho = c0^2 at rho0, Tait's gamma = 7 shortcut agrees with pow(), and
// the settings of constant/transportProperties choose and check the model.

#include "core/Dictionary.hpp"
#include "sph/EquationOfState.hpp"
#include "sph/SphSettings.hpp"
#include "support/RoundOff.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace meniscus {
namespace {

constexpr double rho0 = 1000;
constexpr double c0 = 50;

// Round-off floors (support/RoundOff.hpp; the double build keeps each literal, the max
// below never exceeds it there): a density carries ulps of rho, a pressure ulps of the
// stiffness B = rho0 c0^2 / gamma (p = B ((rho/rho0)^gamma - 1) is a difference of terms of
// size B), and a density's round-off is c^2 times that in pressure.
double pressureFloor(double doubleTolerance, double ulps, double stiffness) {
    return std::max(doubleTolerance, ulps * test::realEpsilon * stiffness);
}
// The central difference's step in density: 1e-3 kg/m^3 in double (truncation 1e-10 of the
// slope), 1 kg/m^3 in float, where rho0 +- 1e-3 is not representable (float's spacing at
// 1000 is 6e-5) and the pressures' round-off, ulps of B, is divided by the step.
constexpr double slopeStep = test::realIsFloat ? 1.0 : 1e-3;

const EquationOfStateModel allModels[] = {EquationOfStateModel::tait, EquationOfStateModel::linear,
                                          EquationOfStateModel::idealGas};

TEST(EquationOfState, PressureAndDensityInvertEachOther) {
    for (const EquationOfStateModel model : allModels) {
        const EquationOfState eos(model, rho0, c0, 7);
        // Densities from strong expansion to strong compression; pressures around p(rho0).
        for (const double rho : {900.0, 990.0, 1000.0, 1013.0, 1100.0})
            EXPECT_NEAR(eos.density(eos.pressure(rho)), rho, test::roundOffFloor(1e-12, 2) * rho)
                << toString(model) << " rho " << rho;
        const double background = eos.backgroundPressure();
        for (const double p : {-1e4, 0.0, 1e3, 2e4})
            EXPECT_NEAR(eos.pressure(eos.density(background + p)), background + p,
                        pressureFloor(1e-8 * (1 + std::abs(background + p)), 2, 1.5 * rho0 * c0 * c0))
                << toString(model) << " p " << p;
    }
}

TEST(EquationOfState, SlopeIsC0SquaredAtRho0) {
    for (const EquationOfStateModel model : allModels) {
        const EquationOfState eos(model, rho0, c0, 7);
        EXPECT_DOUBLE_EQ(eos.pressure(rho0), eos.backgroundPressure()) << toString(model);
        // Central difference: exact for the linear laws, O(1e-10) relative for Tait.
        const double slope = (eos.pressure(rho0 + slopeStep) - eos.pressure(rho0 - slopeStep)) / (2 * slopeStep);
        EXPECT_NEAR(slope, c0 * c0, pressureFloor(1e-6 * c0 * c0, 4 / slopeStep, rho0 * c0 * c0)) << toString(model);
        EXPECT_NEAR(eos.densityPerPressure(rho0, eos.pressure(rho0)), 1.0 / (c0 * c0),
                    std::max(1e-15, 2 * test::realEpsilon / (c0 * c0)))
            << toString(model);
    }
    // Away from rho0 only the linear laws keep the slope; densityPerPressure is 1/slope there.
    const EquationOfState tait(EquationOfStateModel::tait, rho0, c0, 7);
    const double rho = 1030;
    const double slope = (tait.pressure(rho + slopeStep) - tait.pressure(rho - slopeStep)) / (2 * slopeStep);
    const double slopeFloor = 4 / slopeStep * test::realEpsilon * rho0 * c0 * c0;
    EXPECT_NEAR(slope, c0 * c0 * std::pow(rho / rho0, 6), std::max(1e-6 * slope, slopeFloor));
    EXPECT_NEAR(tait.densityPerPressure(rho, tait.pressure(rho)), 1.0 / slope,
                std::max(1e-6 / slope, slopeFloor / (slope * slope)));
}

TEST(EquationOfState, ModelsHaveTheirTextbookForms) {
    const EquationOfState tait(EquationOfStateModel::tait, rho0, c0, 7);
    const EquationOfState linear(EquationOfStateModel::linear, rho0, c0);
    const EquationOfState idealGas(EquationOfStateModel::idealGas, rho0, c0);
    const double rho = 1013;
    EXPECT_NEAR(tait.pressure(rho), rho0 * c0 * c0 / 7 * (std::pow(rho / rho0, 7) - 1), pressureFloor(1e-9, 8, rho0 * c0 * c0 / 7));
    EXPECT_NEAR(linear.pressure(rho), c0 * c0 * (rho - rho0), 1e-9);
    EXPECT_NEAR(idealGas.pressure(rho), c0 * c0 * rho, 1e-9);
    EXPECT_EQ(idealGas.backgroundPressure(), rho0 * c0 * c0);
    EXPECT_EQ(linear.backgroundPressure(), 0.0);
    EXPECT_EQ(tait.backgroundPressure(), 0.0);
    // The gamma = 7 shortcut and std::pow agree.
    const EquationOfState general(EquationOfStateModel::tait, rho0, c0, 7.0000000001);
    EXPECT_NEAR(tait.pressure(rho), general.pressure(rho), 1e-4);
    const EquationOfState soft(EquationOfStateModel::tait, rho0, c0, 1.4);
    EXPECT_NEAR(soft.pressure(rho), rho0 * c0 * c0 / 1.4 * (std::pow(rho / rho0, 1.4) - 1), pressureFloor(1e-9, 2, rho0 * c0 * c0 / 1.4));
}

TEST(EquationOfState, BadParametersAreFatalAndNamed) {
    const auto keywordOf = [](auto construct) {
        try {
            construct();
        } catch (const FatalError& error) {
            return error.keyword();
        }
        return std::string("no error");
    };
    EXPECT_EQ(keywordOf([] { EquationOfState(EquationOfStateModel::tait, 0, c0); }), "rho0");
    EXPECT_EQ(keywordOf([] { EquationOfState(EquationOfStateModel::linear, rho0, -1); }), "c0");
    EXPECT_EQ(keywordOf([] { EquationOfState(EquationOfStateModel::tait, rho0, c0, 0.5); }),
              "gamma");
    EXPECT_EQ(keywordOf([] { EquationOfState(EquationOfStateModel::linear, rho0, c0, 0.5); }),
              "no error")
        << "gamma is not a parameter of the linear law";
    EXPECT_EQ(keywordOf([] { equationOfStateModel("stiffenedGas"); }), "model");
}

TransportSettings transport(const std::string& eos) {
    return readTransportSettings(Dictionary::parse(
        "rho0 1000;\nnu 1e-6;\nequationOfState { " + eos + " }\n", "constant/transportProperties"));
}

TEST(EquationOfState, TransportPropertiesChooseTheModel) {
    EXPECT_EQ(transport("model tait; c0 auto; gamma 7;").equationOfState, "tait");
    const TransportSettings linear = transport("model linear; c0 30;");
    EXPECT_EQ(linear.equationOfState, "linear");
    const EquationOfState eos = equationOfStateFor(linear, 30);
    EXPECT_EQ(eos.model, EquationOfStateModel::linear);
    EXPECT_DOUBLE_EQ(eos.pressure(1001), 900.0);
    EXPECT_EQ(equationOfStateFor(transport("model idealGas; c0 auto;"), 10).model,
              EquationOfStateModel::idealGas);

    try {
        transport("model stiffenedGas; c0 auto;");
        FAIL() << "an unknown model was accepted";
    } catch (const FatalError& error) {
        EXPECT_EQ(error.keyword(), "model");
        EXPECT_EQ(error.where().file, "constant/transportProperties");
        EXPECT_EQ(error.where().line, 3);
        for (const char* name : {"tait", "linear", "idealGas"})
            EXPECT_NE(error.message().find(name), std::string::npos) << error.message();
    }
    try {
        transport("model linear; c0 auto; gamma 7;");
        FAIL() << "gamma was accepted for the linear law";
    } catch (const FatalError& error) {
        EXPECT_EQ(error.keyword(), "gamma");
        EXPECT_NE(error.message().find("tait"), std::string::npos) << error.message();
    }
}

}  // namespace
}  // namespace meniscus
