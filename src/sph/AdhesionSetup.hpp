#pragma once
// The run's adhesion (sph/Adhesion.hpp) from the wetting settings: beta per wall group, given
// or converted from the contact angle (sph/AdhesionCalibration.hpp), and the log's account
// of each coefficient and where it came from.

#include "core/Real.hpp"
#include "sph/Adhesion.hpp"
#include "sph/AdhesionCalibration.hpp"
#include "sph/AdhesionSettings.hpp"

#include <ostream>
#include <string>
#include <vector>

namespace meniscus {

// sigma: the surface-tension model's sigma in N/m (for a contact angle); support h_c.
template <int Dim>
AkinciAdhesion<Dim> makeAkinciAdhesion(const WettingSettings& wetting, Real sigma, Real rho0,
                                       Real support, const std::string& kernelName,
                                       Real hOverDx, std::ostream& how) {
    std::vector<Real> beta(wetting.groupCount, 0.0);
    how << "Wetting (" << wetting.file << "): Akinci 2013 adhesion, kernel constant "
        << (Dim == 3 ? "0.007 / h_c^3.25" : "(13/1200) / h_c^2.25") << ", h_c = " << support
        << " m, Psi_k = rho0 V_k; on the fluid only (the walls are prescribed)\n";
    for (const WettingEntry& entry : wetting.walls) {
        Real& b = beta[static_cast<std::size_t>(entry.groupIndex)];
        how << "    " << entry.group << ": beta = ";
        if (entry.beta) {
            b = *entry.beta;
            how << b << " as given (Young-Dupre would predict "
                << youngDupreContactAngle(b, sigma, rho0, support, Dim) << " degrees";
            if (!(sigma > 0)) how << "; no surface tension: no prediction";
            how << ")\n";
            continue;
        }
        const Real theta = *entry.contactAngle;
        const Real estimate = youngDupreBeta(theta, sigma, rho0, support, Dim);
        const AdhesionCorrection correction =
            readAdhesionCorrection(kernelName, Dim, hOverDx, theta);
        b = correction.factor * estimate;
        how << b << " for contactAngle " << theta
            << " degrees: c beta_YD, beta_YD = (1 + cos theta) sigma / "
            << "(2 k_A rho0^2 h_c^2) = " << estimate << " (sigma = " << sigma
            << " N/m, k_A = " << akinciAdhesionContinuumFactor(Dim)
            << ") and c = " << correction.factor;
        if (correction.measured)
            how << " measured (etc/surfaceTension/akinciAdhesionCalibration, " << correction.note
                << ")\n";
        else
            how << " (--> WARNING: no measured correction for " << kernelName << ", " << Dim
                << "D, hOverDx " << hOverDx
                << " in etc/surfaceTension/akinciAdhesionCalibration: the Young-Dupre estimate "
                << "alone, the contact angle is not calibrated)\n";
    }
    return AkinciAdhesion<Dim>(std::move(beta), support);
}

}  // namespace meniscus
