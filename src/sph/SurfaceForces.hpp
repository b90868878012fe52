#pragma once
// The run's surface-tension model, chosen by constant/surfaceProperties (SurfaceSettings.hpp),
// with its coefficient in the model's units and sigma in N/m (given, or its equivalent
// through the continuum relation), for the solver: one call per force evaluation, after the
// momentum sweep (or, for Akinci's model without wetting, its pair term in that sweep:
// preparedForMomentumSweep), and the lines of the log that say what is used and where it
// came from.

#include "core/Real.hpp"
#include "sph/AdhesionSetup.hpp"  // wetting (issue 5): adhesion per wall group
#include "sph/SurfaceCalibration.hpp"
#include "sph/SurfaceEnergy.hpp"
#include "sph/SurfaceSettings.hpp"
#include "sph/SurfaceStress.hpp"
#include "sph/SurfaceTension.hpp"
#include "sph/WallContactAngle.hpp"  // wetting with csf: the walls' contact-angle condition

#include <cmath>
#include <limits>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>

namespace meniscus {

template <int Dim, class Kernel>
class SurfaceForces {
public:
    // spacing: the particles' dx (the pairwise model's continuum relation needs their mass).
    SurfaceForces(const SurfaceTensionSettings& settings, const Kernel& kernel, Real hOverDx, Real rho0,
                  Real spacing, const WettingSettings& wetting = {})
        : settings_(settings) {
        const Real support = kernel.support();
        std::ostringstream how;
        switch (settings.model) {
            case SurfaceTensionModel::none: break;
            case SurfaceTensionModel::akinci: {
                const AkinciCorrection correction = readAkinciCorrection(Kernel::name, Dim, hOverDx);
                const Real perGamma =
                    correction.factor * AkinciCohesionKernel<Dim>::continuumFactor * rho0 * rho0 * support * support;
                gamma_ = settings.gamma ? *settings.gamma : *settings.sigma / perGamma;
                sigma_ = settings.sigma ? *settings.sigma : *settings.gamma * perGamma;
                how << (settings.sigma ? "gamma = sigma / (f k rho0^2 h_c^2)" : "sigma = f k gamma rho0^2 h_c^2")
                    << " with the continuum relation k = " << AkinciCohesionKernel<Dim>::continuumFactor << " ("
                    << (Dim == 3 ? "21/7040" : "395/(25536 pi)") << "), h_c = " << support << " m and f = "
                    << correction.factor;
                if (correction.measured)
                    how << " from etc/surfaceTension/akinciCalibration (" << correction.note << ")";
                else
                    how << " (--> WARNING: no measured correction for " << Kernel::name << ", " << Dim
                        << "D, hOverDx " << hOverDx << " in etc/surfaceTension/akinciCalibration: "
                        << "the continuum relation alone, sigma is not calibrated)";
                model_.template emplace<AkinciSurfaceTension<Dim>>(gamma_, rho0, support);
                break;
            }
            case SurfaceTensionModel::pairwise: {
                gamma_ = *settings.gamma;
                const Real mass = rho0 * std::pow(spacing, Dim);
                sigma_ = flatSurfaceTension<Dim>([&](Real r) { return gamma_ * r * kernel.value(r) / mass; },
                                                 rho0, support);
                how << "the equivalent sigma from the continuum relation of the pair force alpha m_j r W(r) "
                       "(uncalibrated; used for the capillary time step only)";
                model_.template emplace<PairwiseCohesion<Dim, Kernel>>(gamma_, kernel);
                break;
            }
            case SurfaceTensionModel::csf: {
                sigma_ = *settings.sigma;
                how << "sigma as given; curvature of Adami, Hu & Adams 2010 (normals where |grad c| > "
                    << ContinuumSurfaceForce<Dim>::normalThreshold << " / h)";
                auto& csf = model_.template emplace<ContinuumSurfaceForce<Dim>>(sigma_, kernel.h);
                csf.correctedColourGradient = settings.correctedColourGradient;
                if (settings.correctedColourGradient)
                    how << "; colour gradient with the kernel-gradient correction (L_i + L_j) / 2 grad W "
                           "(Bonet & Lok 1999)";
                if (settings.interfaceCurvature) {
                    csf.useInterfaceCurvature(kernel);
                    how << "; curvature moved out to the interface by the depth that each kernel sum has in a "
                           "flat interface's colour (to h at most)";
                }
                csf.extendCurvature = settings.extendCurvature;
                if (settings.extendCurvature)
                    how << "; below the threshold the neighbours' mean curvature and the particle's own grad c";
                addWallContactAngle(csf, wetting, kernel.h, spacing, how);
                break;
            }
            case SurfaceTensionModel::surfaceStress:  // session 5: measured, not better than csf
                sigma_ = *settings.sigma;
                how << "sigma as given; the capillary stress 2 sigma (I |grad c| - grad c grad c / |grad c|) of "
                       "Lafaurie et al. 1994 in the pairwise form of Hu & Adams 2006 (momentum-conserving; --> WARNING: "
                       "not validated, it breaks a drop up at R/dx = 20: doc/validation.md)";
                model_.template emplace<SurfaceStressTension<Dim>>(sigma_);
                break;
            case SurfaceTensionModel::surfaceEnergy:  // session 5: measured, not better than csf
                sigma_ = *settings.sigma;
                how << "sigma as given; minus the gradient of the surface energy 2 sigma sum V phi(grad c), "
                       "phi = sqrt(|grad c|^2 + eps^2) - eps, eps = "
                    << SurfaceEnergyTension<Dim, Kernel>::bulkGradient << " / h (pair forces, energy-conserving; --> WARNING: not validated, the mode-2 period of a "
                       "drop is 18-43% short and the Laplace jump 1.9 sigma/R: doc/validation.md)";
                model_.template emplace<SurfaceEnergyTension<Dim, Kernel>>(sigma_, kernel);
                break;
        }
        how_ = how.str();
        // Wetting: Akinci's adhesion, in the same sweep, only for a case that asks for it
        // (with csf a contactAngle is the wall condition above, so only `beta` entries).
        WettingSettings adhesionWalls = wetting;
        if (settings.model == SurfaceTensionModel::csf)
            std::erase_if(adhesionWalls.walls, [](const WettingEntry& entry) { return entry.contactAngle.has_value(); });
        if (adhesionWalls.enabled()) {
            std::ostringstream adhesionHow;
            adhesion_.emplace(
                makeAkinciAdhesion<Dim>(adhesionWalls, sigma_, rho0, support, Kernel::name, hOverDx, adhesionHow));
            adhesionHow_ = adhesionHow.str();
        }
    }

    bool enabled() const { return settings_.model != SurfaceTensionModel::none; }
    bool active() const { return enabled() || adhesion_.has_value(); }  // surface tension or wetting
    Real sigma() const { return sigma_; }  // N/m (equivalent, for pairwise)

    // Whether the model gathers, and so needs a list of both sides of every pair
    // (surfaceStress, surfaceEnergy; csf with a wall contact angle, whose condition gathers,
    // or with adhesion, which a gathering model takes in its gather); the pair models
    // (akinci, pairwise, adhesion alone) and csf's own passes run over the pair-once list.
    bool needsBothSidesList() const {
        return std::visit(
            [this](const auto& model) {
                using Model = std::decay_t<decltype(model)>;
                if constexpr (std::is_same_v<Model, std::monostate>) return false;
                else if constexpr (std::is_same_v<Model, ContinuumSurfaceForce<Dim>>)
                    return static_cast<bool>(model.correctNormals) || adhesion_.has_value();
                else return !PairSurfaceModel<Model, Dim>;
            },
            model_);
    }

    // Akinci's model without wetting, its normals prepared for these positions and densities:
    // the solver then adds its pair accelerations in the momentum sweep (sph/Interaction.hpp,
    // `surfacePairs`) and does not call addTo. nullptr for every other model, and with
    // adhesion (its wall pairs belong to the sweep of addTo).
    const AkinciSurfaceTension<Dim>* preparedForMomentumSweep(const ParticleSet<Dim>& particles,
                                                              const NeighbourList& neighbours) {
        auto* akinci = std::get_if<AkinciSurfaceTension<Dim>>(&model_);
        if (!akinci || adhesion_ || needsBothSidesList()) return nullptr;
        akinci->prepare(particles, neighbours);
        return akinci;
    }

    // Adds F_i / m_i to the fluid's accelerations; returns the fluid's largest |a| after.
    Real addTo(ParticleSet<Dim>& particles, const NeighbourList& neighbours) {
        if (neighbours.eachPairOnce() && needsBothSidesList())
            throw std::logic_error("SurfaceForces::addTo: " + toString(settings_.model) +
                                   " gathers from a list of both sides, given a pair-once list");
        return std::visit(
            [&](auto& model) -> Real {
                if constexpr (std::is_same_v<std::decay_t<decltype(model)>, std::monostate>) {
                    NoCohesion<Dim> none;
                    return adhesion_ ? addSurfaceAndAdhesionForces(particles, neighbours, none, *adhesion_) : 0.0;
                } else {
                    return adhesion_ ? addSurfaceAndAdhesionForces(particles, neighbours, model, *adhesion_)
                                     : addSurfaceForces(particles, neighbours, model);
                }
            },
            model_);
    }

    void describe(std::ostream& log) const {
        log << "Surface tension: " << toString(settings_.model);
        if (!enabled()) {
            log << "\n" << adhesionHow_;
            return;
        }
        log << " (" << settings_.file << "): sigma = " << sigma_ << " N/m";
        if (settings_.model == SurfaceTensionModel::akinci || settings_.model == SurfaceTensionModel::pairwise)
            log << ", " << (settings_.model == SurfaceTensionModel::akinci ? "gamma" : "alpha") << " = " << gamma_;
        log << "; " << how_ << "\n" << adhesionHow_;
    }

private:
    // csf with `contactAngle` entries: Brackbill's wall condition on the normals
    // (sph/WallContactAngle.hpp), through the model's normal-correction hook.
    static void addWallContactAngle(ContinuumSurfaceForce<Dim>& csf, const WettingSettings& wetting, Real h,
                                    Real spacing, std::ostream& how) {
        std::vector<Real> angle(wetting.groupCount, std::numeric_limits<Real>::quiet_NaN());
        bool any = false;
        for (const WettingEntry& entry : wetting.walls)
            if (entry.contactAngle) {
                angle[static_cast<std::size_t>(entry.groupIndex)] = *entry.contactAngle;
                how << (any ? ", " : "; wall contact angle (Brackbill 1992 n = n_w cos theta + t_w sin theta on "
                                     "the normals near the wall, the wall in the colour): ")
                    << entry.group << " " << *entry.contactAngle << " degrees";
                any = true;
            }
        if (!any) return;
        using Vectors = std::vector<Eigen::Matrix<Real, Dim, 1>>;
        csf.correctNormals = [condition = WallContactAngle<Dim>(std::move(angle), h, spacing, csf.minimumGradient)](
                                 const ParticleSet<Dim>& particles, const NeighbourList& neighbours,
                                 Vectors& gradient, Vectors& unitNormal, std::vector<std::uint8_t>& hasNormal) {
            condition.correct(particles, neighbours, gradient, unitNormal, hasNormal);
        };
    }

    SurfaceTensionSettings settings_;
    Real gamma_ = 0, sigma_ = 0;
    std::string how_, adhesionHow_;
    std::optional<AkinciAdhesion<Dim>> adhesion_;  // wetting
    std::variant<std::monostate, AkinciSurfaceTension<Dim>, PairwiseCohesion<Dim, Kernel>, ContinuumSurfaceForce<Dim>,
                 SurfaceStressTension<Dim>, SurfaceEnergyTension<Dim, Kernel>>
        model_;
};

}  // namespace meniscus
