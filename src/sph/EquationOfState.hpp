#pragma once
// Equations of state for weakly compressible SPH: pressure from density and back,
// `equationOfState { model tait | linear | idealGas; c0 auto | <m/s>; gamma 7; }` in
// constant/transportProperties. Every model has dp/drho = c0^2 at rho0, so that c0 is the
// numerical sound speed of the reference state and `c0 auto` (sph/SoundSpeed.hpp) chooses it
// the same way for all three.
//
//   tait      p = B [(rho / rho0)^gamma - 1],  B = rho0 c0^2 / gamma
//             (Batchelor 1967; Monaghan 1994, J. Comput. Phys. 110:399, eq. 3.3);
//             rho = rho0 (1 + p / B)^(1/gamma).  dp/drho = c0^2 (rho / rho0)^(gamma - 1).
//   linear    p = c0^2 (rho - rho0): Tait to first order in rho - rho0 (the same eq. 3.3,
//             linearised); rho = rho0 + p / c0^2.  dp/drho = c0^2 everywhere.
//   idealGas  p = c0^2 rho (Morris, Fox & Zhu 1997, J. Comput. Phys. 136:214, the
//             isothermal equation of state of their sec. 2); rho = p / c0^2.
//             dp/drho = c0^2 everywhere. The pressure at rest is rho0 c0^2, not 0: a
//             background pressure, which removes the tensile instability of negative
//             pressure but pushes a free surface outward (nothing outside balances it), so
//             it suits confined flows. backgroundPressure() says what p(rho0) is, and the
//             hydrostatic initial state counts its depth pressure from there.
//
// The model is chosen by name at run time and dispatched with a switch: pressure() is
// evaluated once per particle and step (and density() once per wall particle), not per
// pair, so the switch costs nothing measurable next to the neighbour sums.

#include "core/Real.hpp"
#include "core/Error.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace meniscus {

enum class EquationOfStateModel { tait, linear, idealGas };

inline const std::vector<std::string>& equationOfStateNames() {
    static const std::vector<std::string> names{"tait", "linear", "idealGas"};
    return names;
}

// The model of a name from equationOfStateNames(); anything else is a FatalError listing them
// (dictionaries check the name first with getChoice, so this is the last line of defence).
inline EquationOfStateModel equationOfStateModel(const std::string& name) {
    if (name == "tait") return EquationOfStateModel::tait;
    if (name == "linear") return EquationOfStateModel::linear;
    if (name == "idealGas") return EquationOfStateModel::idealGas;
    throw FatalError("unknown equation of state '" + name +
                         "'; valid choices: " + listChoices(equationOfStateNames()),
                     SourceLocation{}, "model");
}

inline const char* toString(EquationOfStateModel model) {
    switch (model) {
        case EquationOfStateModel::tait:
            return "tait";
        case EquationOfStateModel::linear:
            return "linear";
        case EquationOfStateModel::idealGas:
            return "idealGas";
    }
    return "?";
}

class EquationOfState {
public:
    // Throws FatalError (keyword rho0, c0 or gamma) for a non-positive or non-finite rho0 or
    // c0, or a Tait exponent below 1.
    EquationOfState(EquationOfStateModel model, Real rho0, Real c0, Real gamma = 7.0)
        : model(model), rho0(rho0), c0(c0), gamma(gamma) {
        require(rho0 > 0 && std::isfinite(rho0), "rho0",
                "the reference density rho0 must be positive");
        require(c0 > 0 && std::isfinite(c0), "c0", "the sound speed c0 must be positive");
        if (model == EquationOfStateModel::tait)
            require(gamma >= 1 && std::isfinite(gamma), "gamma",
                    "Tait's exponent gamma must be at least 1");
        c0Squared_ = c0 * c0;
        inverseC0Squared_ = 1.0 / c0Squared_;
        stiffness_ = rho0 * c0Squared_ / gamma;
        inverseRho0_ = 1.0 / rho0;
        gammaIsSeven_ = gamma == 7.0;
    }

    Real pressure(Real rho) const {
        switch (model) {
            case EquationOfStateModel::tait: {
                const Real ratio = rho * inverseRho0_;
                if (gammaIsSeven_) {  // the usual gamma = 7 without pow()
                    const Real r2 = ratio * ratio;
                    return stiffness_ * (r2 * r2 * r2 * ratio - Real(1));
                }
                return stiffness_ * (std::pow(ratio, gamma) - Real(1));
            }
            case EquationOfStateModel::linear:
                return c0Squared_ * (rho - rho0);
            case EquationOfStateModel::idealGas:
                return c0Squared_ * rho;
        }
        return Real(0);
    }

    // The inverse of pressure(): the density at pressure p.
    Real density(Real p) const {
        switch (model) {
            case EquationOfStateModel::tait:
                return rho0 * std::pow(Real(1) + p / stiffness_, Real(1) / gamma);
            case EquationOfStateModel::linear:
                return rho0 + p / c0Squared_;
            case EquationOfStateModel::idealGas:
                return p / c0Squared_;
        }
        return rho0;
    }

    // drho/dp = 1 / c^2 at the state (rho, p = pressure(rho)), from both so that Tait needs
    // no pow(): dp/drho = gamma B (rho / rho0)^gamma / rho = gamma (B + p) / rho.
    Real densityPerPressure(Real rho, Real p) const {
        if (model == EquationOfStateModel::tait) return rho / (gamma * (stiffness_ + p));
        return inverseC0Squared_;
    }

    // p(rho0): 0 for tait and linear, rho0 c0^2 for idealGas.
    Real backgroundPressure() const {
        return model == EquationOfStateModel::idealGas ? rho0 * c0Squared_ : Real(0);
    }
    Real soundSpeed() const { return c0; }

    EquationOfStateModel model;
    Real rho0, c0, gamma;

private:
    static void require(bool ok, const char* keyword, const std::string& message) {
        if (!ok) throw FatalError(message, SourceLocation{}, keyword);
    }

    Real c0Squared_ = 0, inverseC0Squared_ = 0, stiffness_ = 0, inverseRho0_ = 0;
    bool gammaIsSeven_ = false;
};

}  // namespace meniscus
