#include "sph/Solver.hpp"

#include "core/ControlDictWatcher.hpp"
#include "core/Log.hpp"
#include "core/PhaseTimes.hpp"
#include "core/StopSignal.hpp"
#include "core/TimeControl.hpp"
#include "core/TimeName.hpp"
#include "fields/TimeDirectory.hpp"
#include "search/CellList.hpp"
#include "search/NeighbourList.hpp"
#include "search/PeriodicHalo.hpp"
#include "sph/BoundaryProperties.hpp"
#include "sph/EquationOfState.hpp"
#include "sph/CaseState.hpp"
#include "sph/GeneralizedWall.hpp"
#include "sph/Interaction.hpp"
#include "sph/KernelCorrection.hpp"
#include "sph/Kernels.hpp"
#include "sph/ParticleShifting.hpp"
#include "sph/SoundSpeed.hpp"
#include "sph/SphSettings.hpp"
#include "sph/SummationDensity.hpp"
#include "sph/AdhesionSettings.hpp"
#ifndef MENISCUS_NO_SURFACE_FORCES
#include "sph/SurfaceForces.hpp"
#endif
#include "sph/SurfaceSettings.hpp"
#include "sph/TimeStepLimit.hpp"


#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <iomanip>
#include <limits>
#include <optional>
#include <ostream>
#include <sstream>

namespace meniscus {

#ifdef MENISCUS_NO_SURFACE_FORCES
// A build without the surface-tension and adhesion code (cmake -DMENISCUS_SURFACE_TENSION=OFF):
// the time loop's calls compile to nothing, so that benchmarks/payForWhatYouUse.sh can
// compare a case without surface tension against a solver that has none (issue 8).
template <int Dim, class Kernel>
struct SurfaceForces {
    SurfaceForces(const SurfaceTensionSettings&, const Kernel&, double, double, double, const WettingSettings&) {}
    static constexpr bool enabled() { return false; }
    static constexpr bool active() { return false; }
    static constexpr bool needsBothSidesList() { return false; }
    static constexpr double sigma() { return 0.0; }
    double addTo(ParticleSet<Dim>&, const NeighbourList&) { return 0.0; }
    void describe(std::ostream&) const {}
};
#endif

namespace {

// c0 auto is chosen from the case's first time directory (the state meniscusGen wrote),
// not from the start state: a restarted run must keep the equation of state it had, and
// meniscusGen chose the hydrostatic densities with the same c0.
double soundSpeedFor(const TransportSettings& transport, const Snapshot& firstState,
                     const Eigen::Vector3d& gravity, double spacing, std::ostream& log) {
    const SoundSpeedChoice choice =
        chooseSoundSpeed(transport, firstState.position, firstState.isFluid, gravity, spacing);
    log << "Sound speed: c0 = " << choice.c0 << " m/s (" << choice.reason << ")\n"
        << "Equation of state: " << transport.equationOfState;
    if (transport.equationOfState == "tait") log << " (gamma " << transport.gamma << ")";
    if (transport.equationOfState == "idealGas")
        log << " (background pressure rho0 c0^2 = " << transport.rho0 * choice.c0 * choice.c0 << " Pa)";
    log << "\n";
    return choice.c0;
}

// system/sphSchemes `integrator` (TimeLoop::integrateStep has the schemes and their papers).
enum class Integrator { symplectic, euler, rk2, predictorCorrector };

Integrator integratorNamed(const std::string& name) {
    if (name == "euler") return Integrator::euler;
    if (name == "rk2") return Integrator::rk2;
    if (name == "predictorCorrector") return Integrator::predictorCorrector;
    return Integrator::symplectic;  // SphSettings.cpp has checked the name
}

template <int Dim, class Kernel>
class TimeLoop final : public SnapshotSource {
public:
    using Vector = RealVector<Dim>;

    TimeLoop(const SolverOptions& options, const Domain& domain, const CaseSettings& settings,
             const BoundaryProperties& boundaries, TimeControl& control, const Snapshot& initial,
             double soundSpeed, std::ostream& log, const SurfaceTensionSettings& surface,
             const WettingSettings& wetting)
        : options_(options), domain_(domain), settings_(settings), boundaries_(boundaries),
          control_(control), log_(log),
          kernel_(settings.scheme.hOverDx * domain.spacing),
          eos_(equationOfStateFor(settings.transport, soundSpeed)),
          surface_(surface, kernel_, settings.scheme.hOverDx, settings.transport.rho0, domain.spacing, wetting),
          generalizedWall_(settings.scheme.walls == "generalizedWall"),
          summationDensity_(settings.scheme.density == "summation"),
          laminarViscosity_(settings.scheme.viscosity == "laminar"),
          shifting_(settings.scheme.shifting == "sun"),
          correctedPressureGradient_(settings.scheme.pressureGradientCorrection == "kernelGradient"),
          movingWalls_(boundaries.anyMotion()),
          acceleratingWalls_(std::any_of(boundaries.motions.begin(), boundaries.motions.end(), [](const WallMotion& m) {
              return m.type == WallMotionType::oscillating || m.type == WallMotionType::table ||
                     m.type == WallMotionType::rotation;
          })),
          rotatingWalls_(std::any_of(boundaries.motions.begin(), boundaries.motions.end(),
                                     [](const WallMotion& m) { return m.type == WallMotionType::rotation; })),
          integrator_(integratorNamed(settings.scheme.integrator)) {
        const std::size_t n = initial.size();
        particles_.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            particles_.position[i] = toReal(initial.position[i].template head<Dim>());
            particles_.velocity[i] = toReal(initial.velocity[i].template head<Dim>());
            particles_.density[i] = initial.density[i];
            particles_.mass[i] = initial.mass[i];
            particles_.group[i] = initial.group[i];
            particles_.isFluid[i] = initial.isFluid[i];
            particles_.id[i] = initial.id[i];
            if (!particles_.isFluid[i])  // the wall's motion (constant/boundaryProperties)
                particles_.velocity[i] = toReal(wallMotion(i).velocityAt(control_.time(), position3(i)).template head<Dim>());
        }
        realCount_ = n;
        stageTime_ = control_.time();
        if (integrator_ == Integrator::symplectic && initial.acceleration.size() == n) {
            restartAcceleration_.resize(n);
            for (std::size_t i = 0; i < n; ++i)
                restartAcceleration_[i] = toReal(initial.acceleration[i].template head<Dim>());
        }
        gravity_ = toReal(settings.gravity.template head<Dim>());
        bodyAcceleration_ = toReal((settings.gravity + settings.bodyForce).template head<Dim>());
        parameters_.h = kernel_.h;
        parameters_.c0 = eos_.c0;
        parameters_.artificialAlpha =
            settings.scheme.viscosity == "artificial" ? settings.scheme.artificialAlpha : 0.0;
        parameters_.nu = laminarViscosity_ ? settings.transport.nu : 0.0;
        parameters_.laminarEta2 = settings.scheme.laminarForm == "morris" ? 0.01 * kernel_.h * kernel_.h : 0.0;
        // delta 0 is no diffusion: the sweep then compiles without the term.
        parameters_.diffusionDelta =
            settings.scheme.densityDiffusion != "none" ? settings.scheme.densityDiffusionDelta : 0.0;
        parameters_.diffusionModel = parameters_.diffusionDelta > 0
                                         ? densityDiffusionModel(settings.scheme.densityDiffusion)
                                         : DensityDiffusionModel::none;

        // The search region: the domain and the (fixed) walls, widened by one support so
        // border cells stay small. It depends on nothing that moves, so a restarted run bins
        // particles into the same cells as the uninterrupted one (the summation order, and so
        // the round-off, follows the cells). Fluid that leaves it is binned into the border
        // cells: found, only slower. Moving walls are left out for the same reason (a
        // restart sees them elsewhere).
        Vector lower = toReal(domain.min.template head<Dim>()), upper = toReal(domain.max.template head<Dim>());
        for (std::size_t i = 0; i < n; ++i) {
            if (particles_.isFluid[i] || wallMotion(i).moves()) continue;
            lower = lower.cwiseMin(particles_.position[i]);
            upper = upper.cwiseMax(particles_.position[i]);
        }
        std::array<bool, Dim> periodic{};
        for (const std::string& axis : domain.periodic) periodic[static_cast<std::size_t>(axis[0] - 'x')] = true;
        halo_ = PeriodicHalo<Dim>(periodic, toReal(domain.min.template head<Dim>()), toReal(domain.max.template head<Dim>()));
        periodicAxis_ = periodic;
        // One image per face: a period shorter than the support would need images of images.
        for (int d = 0; d < Dim; ++d)
            if (periodic[static_cast<std::size_t>(d)] && domain.max[d] - domain.min[d] < kernel_.support())
                throw FatalError("the period along " + std::string(1, static_cast<char>('x' + d)) + " (" +
                                     std::to_string(domain.max[d] - domain.min[d]) +
                                     " m) is shorter than the kernel support (" + std::to_string(kernel_.support()) +
                                     " m): lengthen the domain along it",
                                 {(options.caseDir / "constant" / "domain").string(), 0}, "periodic");
        // The surface-tension pre-passes (normals, curvature) give values to the particles
        // with a neighbour row only; the ghosts' copies are not made yet (next step).
        if (halo_.active() && surface_.enabled())
            throw FatalError("surface tension with periodic boundaries is not implemented yet: "
                             "remove `periodic` from the domain or set surfaceTension { model none; }",
                             {(options.caseDir / "constant" / "surfaceProperties").string(), 0}, "surfaceTension");
        // A skin (neighbourListSkin) except with periodic axes, whose ghosts are made anew
        // at each step (search/PeriodicHalo.hpp).
        const char* skinRefused = halo_.active() ? "periodic axes" : nullptr;
        listSkin_ = skinRefused ? Real(0) : Real(settings.scheme.neighbourListSkin * kernel_.support());
        listRadius_ = kernel_.support() + listSkin_;
        cells_.setBounds(lower - Vector::Constant(listRadius_), upper + Vector::Constant(listRadius_), listRadius_);
        if (control_.settings().runTimeModifiable)
            watcher_.emplace(options.caseDir / "system" / "controlDict");
        fluidCount_ = 0;
        for (auto fluid : particles_.isFluid) fluidCount_ += fluid;

        log_ << "Kernel " << Kernel::name << ", h = " << kernel_.h << " m (hOverDx "
             << settings.scheme.hOverDx << "), support " << kernel_.support() << " m\n"
             << "Particles: " << n << " (" << fluidCount_ << " fluid, " << n - fluidCount_ << " wall)\n"
             << "Density: " << settings.scheme.density
             << (summationDensity_ ? " (sum of m_j W_ij over the neighbours; for flows without a free surface, where a truncated sum lowers the density: doc/validation.md)" : " (continuity equation)") << ";  ";
        log_ << "Viscosity: " << settings.scheme.viscosity;
        if (settings.scheme.viscosity == "artificial") log_ << " (alpha " << parameters_.artificialAlpha << ")";
        if (laminarViscosity_)
            log_ << " (Morris, Fox & Zhu 1997, form " << settings.scheme.laminarForm << ", nu = " << parameters_.nu << " m^2/s; time step <= viscous h^2/nu = "
                 << settings.scheme.viscous * kernel_.h * kernel_.h / parameters_.nu << " s)";
        if (shifting_)
            log_ << ";  particle shifting: Sun et al. 2017 (Ma " << settings.scheme.shiftingMach
                 << (settings.scheme.shiftingFreeSurface
                         ? "; free surface by Marrone et al. 2010's lambda, tangential shifts at and near it)"
                         : "; no free-surface treatment (freeSurface no): for periodic or confined flows)");
        if (correctedPressureGradient_)
            log_ << ";  pressure gradient: kernel-gradient correction (Bonet & Lok 1999; L_i blended to I at a free surface)";
        log_ << ";  density diffusion: " << settings.scheme.densityDiffusion;
        if (parameters_.diffusionDelta > 0) log_ << " (delta " << parameters_.diffusionDelta << ")";
        log_ << ";  integrator: " << settings.scheme.integrator << "\n"
             << "Walls: " << settings.scheme.walls
             << (generalizedWall_ ? " (Adami, Hu & Adams 2012: wall pressure extrapolated from the fluid, "
                                    "density from the equation of state)"
                                  : " (Crespo et al. 2007: wall density from the continuity equation)")
             << "; a fluid particle inside a wall's cell (|x - x_w|_inf < dx/2) is reported at each log line\n";
        log_ << "Particles leaving the domain (" << domain.min.template head<Dim>().transpose() << ") to ("
             << domain.max.template head<Dim>().transpose() << "): " << settings.scheme.leavingParticles
             << (settings.scheme.leavingParticles == "remove" ? " (removed and counted)" : " (stop the run)") << "\n";
        if (listSkin_ > 0)
            log_ << "Neighbour list: kept over steps (a Verlet list): searched within " << listRadius_
                 << " m (the support and a skin of " << settings.scheme.neighbourListSkin
                 << " of it), each step its pairs within the support and their weights from the positions; searched again once a particle has moved "
                 << 0.5 * listSkin_ << " m, at each re-ordering (sortInterval " << settings.scheme.sortInterval
                 << ") and at each written time\n";
        else
            log_ << "Neighbour list: searched every step"
                 << (skinRefused ? std::string(" (no neighbourListSkin with ") + skinRefused + ")" : std::string())
                 << "\n";
        logBoundaries();
        surface_.describe(log_);
        log_ << "\n";
    }

    // SnapshotSource
    double time() const override { return control_.time(); }
    long step() const override { return control_.stepIndex(); }
    bool isWriteTime() const override { return writeNow_; }
    // At a log line or a write the last good state was kept at this very step: it is the
    // snapshot, and no second copy of the particles is made (issue 8: memory per particle).
    const Snapshot& snapshot() const override {
        if (lastGood_.step == control_.stepIndex() && lastGood_.size() == realCount_ && realCount_ > 0)
            return lastGood_;
        if (snapshotStep_ != control_.stepIndex()) {
            fillSnapshot(particles_, snapshot_, realCount_);
            snapshot_.time = control_.time();
            snapshot_.step = control_.stepIndex();
            snapshot_.deltaT = lastDeltaT_;
            snapshot_.spacing = domain_.spacing;
            snapshotStep_ = control_.stepIndex();
        }
        return snapshot_;
    }

    // Runs to the end; returns the exit status: 0, or 128 + the signal that stopped it.
    int run(StepObserver* observer) {
        const StopSignalGuard stopSignals;
        int status = 0;
        const auto setUpStart = std::chrono::steady_clock::now();
        rebuildNeighbours(control_.stepIndex());
        evaluateRates();
        if (!restartAcceleration_.empty()) {
            // The symplectic scheme's a^n was computed with u^{n-1/2}; recomputing it with the
            // written u^n would change the first kick (see integrateStep).
            particles_.acceleration.swap(restartAcceleration_);
            restartAcceleration_ = {};
            maxAcceleration_ = fluidMaxNorm(particles_.acceleration);
        }
        inspectState(control_.time(), control_.stepIndex());
        keepLastGoodState();
        if (observer) observer->start(*this);
        // The rates of the start state are not a step: their time (with a first neighbour
        // list that allocates its arrays, seconds at a million particles) is reported on its
        // own, so that the phases of the summary add up to the steps' wall time.
        const auto wallStart = std::chrono::steady_clock::now();
        log_ << "Start-up (neighbour list and rates of the start state): " << std::setprecision(3)
             << std::chrono::duration<double>(wallStart - setUpStart).count() << " s" << std::setprecision(6) << "\n\n";
        phaseTimes_.reset();
        auto reportStart = wallStart;
        long reportStartStep = control_.stepIndex();
        const long logInterval = 100;

        while (control_.running()) {
            TimeStepLimit limit = stableTimeStep(
                kernel_.h, eos_.c0, maxSpeed_, maxAcceleration_, settings_.transport.nu,
                settings_.scheme.courant, settings_.scheme.force, settings_.scheme.viscous);
            if (surface_.enabled())
                limit = withCapillaryLimit(limit, kernel_.h, settings_.transport.rho0, surface_.sigma(),
                                           settings_.scheme.capillary);
            const double deltaT = control_.limitDeltaT(limit.deltaT);
            integrateStep(deltaT);
            lastDeltaT_ = deltaT;
            control_.advance(deltaT);
            writeNow_ = control_.writeTime();

            if (writeNow_ || control_.stepIndex() % logInterval == 0 || !control_.running()) {
                keepLastGoodState();
                checkWallCrossings();
                const auto now = std::chrono::steady_clock::now();
                const double seconds = std::chrono::duration<double>(now - reportStart).count();
                const double rate = seconds > 0 ? double(control_.stepIndex() - reportStartStep) *
                                                      double(realCount_) / seconds
                                                : 0.0;
                log_ << "Time = " << timeName(control_.time(), TimeFormat::General, 6)
                     << "  deltaT = " << std::setprecision(4) << deltaT << " (" << limit.limitedBy << ")"
                     << "  step = " << control_.stepIndex() << "  " << std::setprecision(3) << rate
                     << " particle-steps/s  ETA " << formatDuration(control_.estimatedSecondsLeft()) << std::setprecision(6) << '\n';
                reportStart = now;
                reportStartStep = control_.stepIndex();
            }
            if (writeNow_) {
                write();
                for (const auto& name : control_.directoriesToPurge()) {
                    std::filesystem::remove_all(options_.caseDir / name);
                    log_ << "    Purged " << name << "\n";
                }
            }
            if (observer) {
                const PhaseTimes::Scope timing = phaseTimes_.time(Phase::functionObjects);
                observer->afterStep(*this);
            }
            if (const int signal = StopSignalGuard::received()) {
                if (!writeNow_) write();
                log_ << "--> Stopped by " << StopSignalGuard::name(signal) << " at time " << control_.time()
                     << " (step " << control_.stepIndex() << ") after writing the state; "
                     << "startFrom latestTime continues from it\n";
                status = 128 + signal;
                break;
            }
            if (watcher_ && watcher_->modified()) rereadControlDict();
        }
        if (observer) observer->end(*this);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
        log_ << "\nRun: " << stepsRun_ << " steps to t = " << control_.time() << " s (step "
             << control_.stepIndex() << ") in "
             << formatDuration(wall) << " (" << std::setprecision(3)
             << (wall > 0 ? double(stepsRun_) * double(realCount_) / wall : 0.0)
             << " particle-steps/s with " << options_.threads << " thread(s))" << std::setprecision(6) << "\n";
        phaseTimes_.print(log_, wall);
        if (listSkin_ > 0)
            log_ << "Neighbour list: " << listSearches_ << " searches and " << listRefreshes_
                 << " refreshes (skin " << settings_.scheme.neighbourListSkin << " of the support)\n";
        if (removedParticles_ > 0)
            log_ << "Particles removed outside the domain: " << removedParticles_ << " (the first at time "
                 << firstRemovalTime_ << "); " << realCount_ << " left\n";
        else
            log_ << "Particles removed outside the domain: none\n";
        if (crossingReports_ == 0)
            log_ << "Wall crossings: none (checked at " << crossingChecks_ << " log lines)\n";
        else
            log_ << "Wall crossings: at " << crossingReports_ << " of " << crossingChecks_
                 << " log lines, at most " << maxCrossings_ << " fluid particles inside a wall\n";
        return status;
    }

private:
    // The neighbour list of the positions of the state with step index `stateStep`. Every
    // sortInterval steps of the run's step index (not of this run's count, so that a
    // restarted run re-orders at the same steps as an uninterrupted one) the particles are
    // first re-ordered by cell, so that neighbours are near in memory. The intermediate
    // stages of rk2 and predictorCorrector never re-order (stateStep < 0): the integrator
    // holds arrays of the step's start state in particle order.
    // Periodic axes: the ghosts of the last search are dropped, the real particles wrapped
    // into the domain (and re-ordered), then the new ghosts appended (search/PeriodicHalo.hpp).
    // With a skin (listSkin_ > 0: a Verlet list, Verlet 1967, Phys. Rev. 159:98) the list
    // holds the pairs within the support and the skin at its last search, and is kept while
    // no particle has moved more than half the skin since (then no pair within the support
    // can be missing); a kept list only sorts its pairs again into those within the support
    // (which the sweeps read) and the others, with their weights from the current positions
    // (NeighbourList::refresh). It is searched again at a re-ordering,
    // after particles were removed, and at the last evaluation of a step whose state is
    // written (listForWrite_): a run restarted from a written state then starts from the
    // list the uninterrupted run has, and matches it bit for bit.
    void rebuildNeighbours(long stateStep) {
        const PhaseTimes::Scope timing = phaseTimes_.time(Phase::search);
        if (halo_.active()) halo_.removeGhosts(particles_);
        const bool reorder = stateStep >= 0 && stateStep % settings_.scheme.sortInterval == 0;
        if (listSkin_ > 0 && !listStale_ && !reorder && !(stateStep >= 0 && listForWrite_) && withinSkin()) {
            neighbours_.refresh(particles_.position, kernel_.support(), gradientWeight(kernel_));
            if (surface_.needsBothSidesList())
                bothSidesNeighbours_.refresh(particles_.position, kernel_.support(), gradientWeight(kernel_));
            ++neighbourBuilds_;
            ++listRefreshes_;
            return;
        }
        if (!halo_.active() || reorder) cells_.build(particles_.position, particles_.isFluid.data());
        if (reorder) {
            particles_.reorder(cells_.cellOrder(), neighbours_.scratch());
            // The same list as a new build from the re-ordered positions, without the sort.
            if (!halo_.active()) cells_.followCellOrder();
        }
        if (halo_.active()) {
            halo_.build(particles_, kernel_.support());
            cells_.build(particles_.position, particles_.isFluid.data());
        }
        // Searched once per evaluation, read by every sweep of it; each pair stored once
        // (the sweeps add its terms to both particles, search/PairSums.hpp); fixed walls
        // exchange nothing; ghosts get no row.
        neighbours_.build(cells_, particles_.position, kernel_.support(), particles_.isFluid.data(),
                          gradientWeight(kernel_), realCount_, PairStorage::once, listSkin_);
        ++neighbourBuilds_;
        ++listSearches_;
        if (listSkin_ > 0) {
            listPositions_.resize(realCount_);
#pragma omp parallel for schedule(static)
            for (std::size_t i = 0; i < realCount_; ++i) listPositions_[i] = particles_.position[i];
            listStale_ = false;
        }
        // The surface models that still gather (SurfaceForces::needsBothSidesList: surfaceStress,
        // surfaceEnergy, csf with a wall contact angle or adhesion) read a list of both sides of
        // every pair (doc/design-decisions.md), built only for them; the others run over this one.
        if (surface_.needsBothSidesList())
            bothSidesNeighbours_.build(cells_, particles_.position, kernel_.support(), particles_.isFluid.data(),
                                       gradientWeight(kernel_), realCount_, PairStorage::bothSides, listSkin_);
    }

    // Whether no particle has moved more than half the skin since the list's search.
    bool withinSkin() const {
        const Real limit2 = Real(0.25) * listSkin_ * listSkin_;
        Real largest2 = 0;
#pragma omp parallel for schedule(static) reduction(max : largest2)
        for (std::size_t i = 0; i < realCount_; ++i)
            largest2 = std::max(largest2, (particles_.position[i] - listPositions_[i]).squaredNorm());
        return largest2 <= limit2;
    }

    // L_i of the kernel-gradient correction (sph/KernelCorrection.hpp) for the current list,
    // positions and densities.
    void updateGradientCorrection() {
        kernelGradientCorrections(particles_, neighbours_, gradientCorrection_);
        if (halo_.active()) halo_.refresh(gradientCorrection_);
        gradientCorrectionList_ = neighbourBuilds_;
    }

    // The ghosts' copies of the values the sweeps read, after their sources changed.
    void refreshHalo() {
        if (!halo_.active()) return;
        halo_.refresh(particles_.velocity);
        halo_.refresh(particles_.density);
        halo_.refresh(particles_.pressure);
    }

    // drho/dt of every particle at the current positions and velocities (continuity,
    // Interaction.hpp). Generalized walls: the wall rows are skipped (rate 0), their
    // density is set from the fluid before the forces (updateAccelerations).
    // Density diffusion (sph/DensityDiffusion.hpp): antuono needs the renormalised density
    // gradient of these positions first; fourtakas reads the particles' pressure for their
    // local 1/c^2, that of the last force evaluation (at the intermediate stages of rk2 and
    // predictorCorrector, that of the step's start: a relative difference of order
    // dt drho/dt / rho in a correction term).
    void computeDensityRates() {
        const PhaseTimes::Scope timing = phaseTimes_.time(Phase::density);
        refreshHalo();
        DensityDiffusionInputs<Dim> diffusion;
        diffusion.eos = &eos_;
        diffusion.gravity = gravity_;
        if (parameters_.diffusionModel == DensityDiffusionModel::antuono) {
            if (generalizedWall_)
                renormalisedDensityGradients<Dim, WallDensity::extrapolated>(particles_, neighbours_, densityGradient_);
            else
                renormalisedDensityGradients<Dim, WallDensity::continuity>(particles_, neighbours_, densityGradient_);
            if (halo_.active()) halo_.refresh(densityGradient_);
            diffusion.densityGradient = densityGradient_.data();
        }
        // The kernel-gradient correction of these positions: that of the last force sweep when
        // the list has not changed since (the first density sweep of a symplectic step), else
        // computed from the densities before this step's update.
        if (correctedPressureGradient_ && gradientCorrectionList_ != neighbourBuilds_) updateGradientCorrection();
        visitDensityDiffusion(parameters_.diffusionModel, [&](auto model) {
            constexpr DensityDiffusionModel Model = decltype(model)::value;
            const auto sweep = [&]<WallDensity Walls, bool Corrected>() {
                densityRates<Dim, Model, Walls, Corrected>(particles_, neighbours_, parameters_, diffusion,
                                                           gradientCorrection_.data());
            };
            if (generalizedWall_)
                correctedPressureGradient_ ? sweep.template operator()<WallDensity::extrapolated, true>()
                                           : sweep.template operator()<WallDensity::extrapolated, false>();
            else
                correctedPressureGradient_ ? sweep.template operator()<WallDensity::continuity, true>()
                                           : sweep.template operator()<WallDensity::continuity, false>();
        });
    }

    // rho = rho_start + deltaT drho/dt for the particles whose density is integrated: the
    // fluid, and dynamic walls, which keep a density at or above rho0 so that they never
    // pull fluid onto the wall (as DualSPHysics does for its dynamic boundaries).
    void integrateDensity(const std::vector<Real>& start, const std::vector<Real>& rate, double deltaT) {
        const std::size_t n = realCount_;
        const Real rho0 = Real(settings_.transport.rho0), step = Real(deltaT);
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) integrateDensityOf(i, start[i], rate[i], rho0, step);
    }

    // rho_i = start + step drho/dt for a fluid particle, and for a wall particle of dynamic
    // walls, never below rho0 (generalized walls take theirs from the fluid instead).
    void integrateDensityOf(std::size_t i, Real start, Real rate, Real rho0, Real step) {
        if (particles_.isFluid[i]) particles_.density[i] = start + step * rate;
        else if (!generalizedWall_) particles_.density[i] = std::max(rho0, start + step * rate);
    }

    void sumDensity() {
        const PhaseTimes::Scope timing = phaseTimes_.time(Phase::density);
        summationDensity(particles_, neighbours_, kernel_);
        if (halo_.active()) halo_.refresh(particles_.density);
    }

    // The continuity sweep, then rho += deltaT drho/dt (the symplectic scheme's density step).
    void advanceDensity(double deltaT) {
        computeDensityRates();
        integrateDensity(particles_.density, particles_.densityRate, deltaT);
    }

    // `pressureUpToDate`: the caller has set p = p(rho) of every particle already (in a loop
    // of its own over the particles: one start of the threads fewer).
    void updateAccelerations(bool pressureUpToDate = false) {
        const std::size_t n = realCount_;
        if (!pressureUpToDate) {
#pragma omp parallel for schedule(static)
            for (std::size_t i = 0; i < n; ++i) particles_.pressure[i] = eos_.pressure(particles_.density[i]);
        }
        refreshHalo();
        // Generalized walls: p_w and rho_w from the fluid's new pressure (Adami 2012, eqs.
        // 27-28), after the fluid's equation of state and before the force sweep reads them;
        // with laminar viscosity also the wall velocity of the viscous term (eqs. 22-23).
        // The body force is part of the g of eq. 28.
        const Vector* wallVelocity = nullptr;
        if (generalizedWall_) {
            const PhaseTimes::Scope timing = phaseTimes_.time(Phase::walls);
            WallVelocityOutput<Dim> velocityOutput;
            if (laminarViscosity_) {
                viscousWallVelocity_.resize(particles_.size());
                velocityOutput = {boundaries_.conditions.data(), viscousWallVelocity_.data(),
                                  rotatingWalls_ ? groupAngularVelocities(stageTime_) : nullptr};
                wallVelocity = viscousWallVelocity_.data();
            }
            extrapolateWallPressure(particles_, neighbours_, kernel_, eos_, bodyAcceleration_, velocityOutput,
                                    acceleratingWalls_ ? wallAccelerations(stageTime_) : nullptr);
            refreshHalo();
            if (laminarViscosity_ && halo_.active()) halo_.refresh(viscousWallVelocity_);
        }
        const PhaseTimes::Scope timing = phaseTimes_.time(Phase::forces);
        // The kernel-gradient correction's L_i, from the positions and densities of this stage
        // (the densities have changed since any density sweep used it). A function of the
        // state alone, so that a restart computes the same L as the uninterrupted run.
        if (correctedPressureGradient_) updateGradientCorrection();
        // Akinci's surface tension without wetting: its normals' pre-pass, then its pair term
        // inside the momentum sweep (one pass over the list fewer; session 13 in
        // benchmarks/results/throughput.md). A run without it gets the sweep of no surface term.
        const AkinciSurfaceTension<Dim>* surfacePairs = surface_.preparedForMomentumSweep(particles_, neighbours_);
        const auto withSurface = [&](const auto* surfaceTerm) {
            const auto sweep = [&]<bool Artificial, bool Laminar>() {
                if (correctedPressureGradient_)
                    return accelerations<Dim, Artificial, Laminar, true>(particles_, neighbours_, parameters_,
                                                                         bodyAcceleration_, wallVelocity,
                                                                         gradientCorrection_.data(), surfaceTerm);
                return accelerations<Dim, Artificial, Laminar>(particles_, neighbours_, parameters_,
                                                               bodyAcceleration_, wallVelocity, nullptr, surfaceTerm);
            };
            const bool artificial = parameters_.artificialAlpha > 0;
            return laminarViscosity_ ? (artificial ? sweep.template operator()<true, true>()
                                                   : sweep.template operator()<false, true>())
                                     : (artificial ? sweep.template operator()<true, false>()
                                                   : sweep.template operator()<false, false>());
        };
        const MotionBounds bounds =
            surfacePairs ? withSurface(surfacePairs) : withSurface(static_cast<const NoPairAccelerations<Dim>*>(nullptr));
        maxAcceleration_ = bounds.maxAcceleration;
        // The other surface models, and wetting (sph/SurfaceForces.hpp): a sweep of their own,
        // run only when one is on; it adds F / m to the accelerations.
        if (surface_.active() && !surfacePairs)
            maxAcceleration_ =
                surface_.addTo(particles_, surface_.needsBothSidesList() ? bothSidesNeighbours_ : neighbours_);
        if (shifting_)
            particleShifts(particles_, neighbours_, kernel_, domain_.spacing, settings_.scheme.courant,
                           settings_.scheme.shiftingMach, shift_,
                           settings_.scheme.shiftingFreeSurface ? &shiftingSurface_ : nullptr,
                           [this](std::vector<std::uint8_t>& flags) {
                               if (halo_.active()) halo_.refresh(flags);
                           });
    }

    // a_w of every wall particle at time t (Adami 2012, eq. 28), for accelerating walls.
    const Vector* wallAccelerations(double t) {
        const std::size_t n = realCount_;
        wallAcceleration_.resize(n);
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i)
            wallAcceleration_[i] = particles_.isFluid[i] ? Vector::Zero()
                                                         : Vector(toReal(wallMotion(i).accelerationAt(t, position3(i)).template head<Dim>()));
        return wallAcceleration_.data();
    }

    // Omega of every group at time t (zero but for rotating walls), for the no-slip velocity
    // at a rotating wall's face (sph/GeneralizedWall.hpp).
    const Eigen::Matrix<Real, 3, 1>* groupAngularVelocities(double t) {
        groupAngularVelocity_.resize(boundaries_.motions.size());
        for (std::size_t g = 0; g < boundaries_.motions.size(); ++g)
            groupAngularVelocity_[g] = toReal(boundaries_.motions[g].angularVelocityAt(t) * boundaries_.motions[g].axis);
        return groupAngularVelocity_.data();
    }

    // Particle i's position in 3D (z = 0 in 2D), for the motions of constant/boundaryProperties.
    Eigen::Vector3d position3(std::size_t i) const {
        Eigen::Vector3d x = Eigen::Vector3d::Zero();
        x.template head<Dim>() = toDouble(particles_.position[i]);
        return x;
    }

    // Particle shifting (Sun et al. 2017): the shift of the step's start state, added to the
    // drift. The shift array is in particle order: it is recomputed after every re-ordering.
    void shiftParticles() {
        const std::size_t n = realCount_;
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i)
            if (particles_.isFluid[i]) particles_.position[i] += shift_[i];
    }

    // The motion of the group of wall particle i (constant/boundaryProperties).
    const WallMotion& wallMotion(std::size_t i) const {
        return boundaries_.motions[static_cast<std::size_t>(particles_.group[i])];
    }

    // Moving walls: their particles from time t0 to t1 (exact displacement of the motion),
    // and their velocity that of t1. Called where the integrators move the fluid.
    void advanceWalls(double t0, double t1) {
        if (!movingWalls_) return;
        const std::size_t n = realCount_;
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            if (particles_.isFluid[i]) continue;
            const WallMotion& motion = wallMotion(i);
            if (!motion.moves()) continue;
            const Eigen::Vector3d x = motion.positionAfter(position3(i), t0, t1);
            particles_.position[i] = toReal(x.template head<Dim>());
            particles_.velocity[i] = toReal(motion.velocityAt(t1, x).template head<Dim>());
        }
        stageTime_ = t1;
    }

    void logBoundaries() const {
        if (settings_.bodyForce.squaredNorm() > 0)
            log_ << "Body force: (" << settings_.bodyForce.transpose() << ") m/s^2 on the fluid, besides gravity\n";
        if (!domain_.periodic.empty()) {
            log_ << "Periodic axes:";
            for (const auto& axis : domain_.periodic) log_ << " " << axis;
            log_ << " (halo copies of the particles within one support of the faces)\n";
        }
        for (const GroupInfo& group : domain_.groups) {
            if (group.kind != GroupKind::Wall) continue;
            const auto g = static_cast<std::size_t>(group.index);
            const WallSlipCondition& condition = boundaries_.conditions[g];
            const WallMotion& motion = boundaries_.motions[g];
            if (condition.slip == WallSlip::noSlip && !motion.moves()) continue;
            log_ << "Wall " << group.name << ": "
                 << (condition.slip == WallSlip::noSlip     ? "noSlip"
                     : condition.slip == WallSlip::freeSlip ? "freeSlip"
                                                            : "navierSlip");
            if (condition.slip == WallSlip::navierSlip) log_ << " (slip length " << condition.slipLength << " m)";
            if (motion.type == WallMotionType::constantVelocity)
                log_ << ", constant velocity (" << motion.velocity.transpose() << ") m/s";
            if (motion.type == WallMotionType::surfaceVelocity)
                log_ << ", surface velocity (" << motion.velocity.transpose() << ") m/s (the particles stay)";
            if (motion.type == WallMotionType::oscillating)
                log_ << ", oscillating, amplitude (" << motion.amplitude.transpose() << ") m at " << motion.frequency << " Hz";
            if (motion.type == WallMotionType::table)
                log_ << ", velocity table of " << motion.times.size() << " times from " << motion.times.front() << " to "
                     << motion.times.back() << " s";
            if (motion.type == WallMotionType::rotation) {
                log_ << ", rotation about the axis (" << motion.axis.transpose() << ") through (" << motion.origin.transpose()
                     << ") at ";
                if (motion.omegas.empty()) log_ << motion.omega << " rad/s";
                else log_ << "a table of omega at " << motion.times.size() << " times from " << motion.times.front()
                          << " to " << motion.times.back() << " s";
            }
            log_ << "\n";
        }
        if (!laminarViscosity_ && generalizedWall_)
            for (const WallSlipCondition& condition : boundaries_.conditions)
                if (condition.slip != WallSlip::noSlip) {
                    log_ << "--> WARNING: the slip conditions of constant/boundaryProperties act through the "
                            "laminar viscosity, which this run does not use\n";
                    break;
                }
    }

    // Every rate of the current state, with the neighbour list of its positions: the density
    // (summation) or its rate (continuity), the pressure, the walls and the accelerations.
    void evaluateRates() {
        if (summationDensity_) sumDensity();
        else computeDensityRates();
        updateAccelerations();
    }

    // The largest |v| of the fluid particles (speeds for the Courant limit, accelerations
    // for the force limit). Taken from the state at the end of a step, which a restart reads
    // back, so that the restarted run chooses the same time step.
    double fluidMaxNorm(const std::vector<Vector>& values) const {
        const std::size_t n = realCount_;
        double largest2 = 0;
#pragma omp parallel for schedule(static) reduction(max : largest2)
        for (std::size_t i = 0; i < n; ++i)
            if (particles_.isFluid[i]) largest2 = std::max(largest2, double(values[i].squaredNorm()));
        return std::sqrt(largest2);
    }

    // One step of the chosen integrator, from a state whose rates are known (evaluateRates at
    // the end of the previous step, or at the start of the run) to the next state and its
    // rates. The state is (x, u, rho) of the fluid, and rho of dynamic walls; with summation
    // density rho is a function of x and is not integrated. Every scheme ends with the
    // neighbour list and the rates of the new state, so the written p and the force maxima
    // belong to the written positions.
    void integrateStep(double deltaT) {
        ++stepsRun_;
        const long nextStep = control_.stepIndex() + 1;
        listForWrite_ = listSkin_ > 0 && control_.writesAfter(deltaT);
        switch (integrator_) {
            case Integrator::symplectic: symplecticStep(deltaT, nextStep); break;
            case Integrator::euler: eulerStep(deltaT, nextStep); break;
            case Integrator::rk2: heunStep(deltaT, nextStep); break;
            case Integrator::predictorCorrector: predictorCorrectorStep(deltaT, nextStep); break;
        }
        // One loop over the particles for both checks where no particle left the domain (the
        // usual step); else the removal first, then the inspection of what remains.
        const StateScan scan = scanState(true);
        if (scan.outside > 0) {
            handleLeavingParticles(control_.time() + deltaT, nextStep, scan.outside);
            inspectState(control_.time() + deltaT, nextStep);
        } else {
            judgeState(scan, control_.time() + deltaT, nextStep);
        }
    }

    // symplectic: Stormer-Verlet (kick-drift-kick; Leimkuhler & Reich 2004, ch. 2), with the
    // density advanced as a configuration variable together with the positions:
    //   u^{n+1/2} = u^n + dt/2 a^n
    //   x^{n+1}   = x^n + dt u^{n+1/2}
    //   rho^{n+1} = rho^n + dt/2 [R(x^n, u^{n+1/2}) + R(x^{n+1}, u^{n+1/2})]   (or summation)
    //   u^{n+1}   = u^{n+1/2} + dt/2 a(x^{n+1}, rho^{n+1}, u^{n+1/2})
    // with R = drho/dt of the continuity equation. In SPH the density is a function of the
    // positions (summation density), and during the drift the particles move on straight
    // lines at u^{n+1/2}, along which R(x, u^{n+1/2}) is the exact rate of that function: the
    // trapezoidal rule over the drift is second order, as the velocity Verlet scheme for x
    // and u is. (R at x^{n+1} alone is first order: measured on the stretching drop of
    // testSolverIntegrators, order 1.0, errors 5 times those of rk2 at the same step.) R at
    // x^n is taken with the neighbour list of x^n, still there before the search. Advancing
    // density and velocity from the same old state instead (both "kicked") is forward Euler
    // for sound waves and grows without bound: the density sweeps must see the new
    // velocity. A step is one force sweep and two light density sweeps. The acceleration
    // carried to the next step is evaluated with u^{n+1/2}; it is written as dUdt for a
    // restart (Snapshot.hpp).
    void symplecticStep(double deltaT, long nextStep) {
        const double half = 0.5 * deltaT;
        const std::size_t n = realCount_;
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i)
            if (particles_.isFluid[i]) particles_.velocity[i] += Real(half) * particles_.acceleration[i];
        // R(x^n, u^{n+1/2}), kept in the particle arrays so that a re-ordering by the search
        // below carries it along.
        if (!summationDensity_) computeDensityRates();
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i)
            if (particles_.isFluid[i]) particles_.position[i] += Real(deltaT) * particles_.velocity[i];
        if (shifting_) shiftParticles();
        advanceWalls(control_.time(), control_.time() + deltaT);
        rebuildNeighbours(nextStep);
        if (summationDensity_) {
            sumDensity();
        } else {
            start_.densityRate.swap(particles_.densityRate);
            particles_.densityRate.resize(particles_.size());
            computeDensityRates();
            // The mean rate, the density and its pressure in one loop (each a start of the
            // threads, about 15 us with the passive wait policy: benchmarks/results/throughput.md,
            // session 15); the same operations as integrateDensity, then updateAccelerations.
            const Real rho0 = Real(settings_.transport.rho0), step = Real(deltaT);
#pragma omp parallel for schedule(static)
            for (std::size_t i = 0; i < n; ++i) {
                particles_.densityRate[i] = 0.5 * (start_.densityRate[i] + particles_.densityRate[i]);
                integrateDensityOf(i, particles_.density[i], particles_.densityRate[i], rho0, step);
                particles_.pressure[i] = eos_.pressure(particles_.density[i]);
            }
        }
        updateAccelerations(/*pressureUpToDate=*/!summationDensity_);
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i)
            if (particles_.isFluid[i]) particles_.velocity[i] += Real(half) * particles_.acceleration[i];
    }

    // euler: the semi-implicit (symplectic) Euler scheme of the seed code,
    //   u^{n+1} = u^n + dt a^n,  rho^{n+1} = rho^n + dt R(x^n, u^{n+1}),  x^{n+1} = x^n + dt u^{n+1},
    // first order, one force sweep and one density sweep per step. The density takes the
    // new velocity, as the positions do: taking R(x^n, u^n) is forward Euler for sound
    // waves, which grow without bound (measured on the stretching drop of
    // testSolverIntegrators: a non-positive density at Courant numbers 0.15 and 0.31, an
    // error of half a spacing at 0.08).
    void eulerStep(double deltaT, long nextStep) {
        const std::size_t n = realCount_;
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i)
            if (particles_.isFluid[i]) particles_.velocity[i] += Real(deltaT) * particles_.acceleration[i];
        if (!summationDensity_) advanceDensity(deltaT);
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i)
            if (particles_.isFluid[i]) particles_.position[i] += Real(deltaT) * particles_.velocity[i];
        if (shifting_) shiftParticles();
        advanceWalls(control_.time(), control_.time() + deltaT);
        rebuildNeighbours(nextStep);
        if (summationDensity_) sumDensity();
        updateAccelerations();
    }

    // The start state of a two-stage step and its rates, in particle order.
    void saveStartState() {
        start_.position = particles_.position;
        start_.velocity = particles_.velocity;
        start_.density = particles_.density;
        start_.acceleration = particles_.acceleration;
        start_.densityRate = particles_.densityRate;
    }

    // The first stage of rk2 and predictorCorrector: y* = y^n + stageDt F(y^n) from the
    // start state (saved), with the neighbours and rates of y* (no re-ordering: the start
    // state stays in particle order).
    void predictStage(double stageDt) {
        const std::size_t n = realCount_;
        saveStartState();
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            if (!particles_.isFluid[i]) continue;
            particles_.position[i] += Real(stageDt) * particles_.velocity[i];
            particles_.velocity[i] += Real(stageDt) * particles_.acceleration[i];
        }
        if (!summationDensity_) integrateDensity(start_.density, start_.densityRate, stageDt);
        advanceWalls(control_.time(), control_.time() + stageDt);
        rebuildNeighbours(-1);
        evaluateRates();
    }

    // rk2: Heun's method (the explicit trapezoidal rule; Hairer, Norsett & Wanner, Solving
    // ODEs I, sec. II.1), y* = y^n + dt F(y^n), y^{n+1} = y^n + dt/2 [F(y^n) + F(y*)].
    // Second order; two evaluations and two neighbour searches per step.
    void heunStep(double deltaT, long nextStep) {
        const double half = 0.5 * deltaT;
        const std::size_t n = realCount_;
        predictStage(deltaT);
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            if (!particles_.isFluid[i]) continue;
            particles_.position[i] = start_.position[i] + Real(half) * (start_.velocity[i] + particles_.velocity[i]);
            particles_.velocity[i] = start_.velocity[i] + Real(half) * (start_.acceleration[i] + particles_.acceleration[i]);
        }
        if (!summationDensity_) {
#pragma omp parallel for schedule(static)
            for (std::size_t i = 0; i < n; ++i)
                particles_.densityRate[i] = 0.5 * (start_.densityRate[i] + particles_.densityRate[i]);
            integrateDensity(start_.density, particles_.densityRate, deltaT);
        }
        rebuildNeighbours(nextStep);
        evaluateRates();
    }

    // predictorCorrector: the predictor-corrector of Monaghan (1989, J. Comput. Phys.
    // 82:1; as in SPHysics, Gomez-Gesteira et al. 2012, Comput. Geosci. 48:289, eqs. 21-23):
    //   predictor  y^{n+1/2} = y^n + dt/2 F(y^n)
    //   corrector  y^{n+1/2} = y^n + dt/2 F(y^{n+1/2} predicted)
    //   final      y^{n+1}   = 2 y^{n+1/2} - y^n
    // with x^{n+1/2} = x^n + dt/2 u (u of the stage), so x^{n+1} = x^n + dt u^{n+1/2}
    // corrected. Second order; two evaluations and two neighbour searches per step.
    void predictorCorrectorStep(double deltaT, long nextStep) {
        const double half = 0.5 * deltaT;
        const std::size_t n = realCount_;
        predictStage(half);
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            if (!particles_.isFluid[i]) continue;
            const Vector velocityHalf = start_.velocity[i] + Real(half) * particles_.acceleration[i];
            particles_.position[i] = start_.position[i] + Real(deltaT) * velocityHalf;
            particles_.velocity[i] = start_.velocity[i] + Real(deltaT) * particles_.acceleration[i];
        }
        if (!summationDensity_) integrateDensity(start_.density, particles_.densityRate, deltaT);
        advanceWalls(control_.time() + half, control_.time() + deltaT);
        rebuildNeighbours(nextStep);
        evaluateRates();
    }

    // runTimeModifiable: endTime, writeInterval, stopAt and the rest take effect at once.
    // A controlDict that does not read (half-saved, or a typo) keeps the old settings.
    void rereadControlDict() {
        try {
            const TimeControlSettings settings =
                readTimeControlSettings(Dictionary::readFile(watcher_->file()));
            control_.updateSettings(settings);
            log_ << "    Re-read " << watcher_->file().filename().string() << ": endTime "
                 << settings.endTime << ", stopAt " << toString(settings.stopAt) << "\n";
            if (!settings.runTimeModifiable) watcher_.reset();
        } catch (const FatalError& error) {
            log_ << "--> WARNING: kept the previous settings; the modified controlDict does not read:\n"
                 << error.report();
        }
    }

    // After every step: the largest fluid speed (for the Courant limit) and the signs of an
    // unstable run, in one pass. A run is unstable when a position, velocity or density is
    // not finite, a density leaves [rho0/2, 3 rho0/2] (weakly compressible SPH keeps it
    // within a few percent; the sound speed is chosen for 1%), or a fluid particle moves
    // faster than c0 (chosen at ten times the fastest expected flow). It then stops with the
    // last good state written (stopUnstable).
    void inspectState(double time, long step) { judgeState(scanState(false), time, step); }

    // What inspectState and handleLeavingParticles look at, in one loop over the particles:
    // the particles with a bad state, the largest fluid speed, and (countOutside) the fluid
    // particles outside the domain.
    struct StateScan {
        std::size_t bad = 0;
        std::size_t outside = 0;
        double largestSpeed2 = 0;
    };
    StateScan scanState(bool countOutside) const {
        const std::size_t n = realCount_;
        const double lowest = 0.5 * settings_.transport.rho0, highest = 1.5 * settings_.transport.rho0;
        double largestSpeed2 = 0;
        std::size_t bad = 0, outside = 0;
#pragma omp parallel for schedule(static) reduction(max : largestSpeed2) reduction(+ : bad, outside)
        for (std::size_t i = 0; i < n; ++i) {
            const double rho = particles_.density[i];
            bool good = rho >= lowest && rho <= highest;  // false for NaN
            if (particles_.isFluid[i]) {
                const double speed2 = particles_.velocity[i].squaredNorm();
                good = good && particles_.position[i].allFinite() && std::isfinite(speed2);
                if (good) largestSpeed2 = std::max(largestSpeed2, speed2);
                if (countOutside) outside += isOutsideDomain(particles_.position[i]);
            }
            bad += !good;
        }
        return {bad, outside, largestSpeed2};
    }

    void judgeState(const StateScan& scan, double time, long step) {
        maxSpeed_ = std::sqrt(scan.largestSpeed2);
        if (scan.bad > 0 || maxSpeed_ > eos_.c0) stopUnstable(time, step);
    }

    // The state at the last log line (or write) that passed inspectState, to write if the
    // run goes unstable before the next one. Copied every logInterval steps: O(N) once per
    // 100 steps.
    void keepLastGoodState() {
        fillSnapshot(particles_, lastGood_, realCount_);
        lastGood_.time = control_.time();
        lastGood_.step = control_.stepIndex();
        lastGood_.deltaT = lastDeltaT_;
        lastGood_.spacing = domain_.spacing;
    }

    [[noreturn]] void stopUnstable(double time, long step) {
        const std::size_t n = realCount_;
        const double rho0 = settings_.transport.rho0;
        std::size_t culprit = n;
        std::string quantity;
        for (std::size_t i = 0; i < n && culprit == n; ++i) {
            std::ostringstream what;
            const double rho = particles_.density[i];
            const bool fluid = particles_.isFluid[i] != 0;
            if (fluid && !particles_.position[i].allFinite()) what << "a non-finite position";
            else if (fluid && !particles_.velocity[i].allFinite()) what << "a non-finite velocity";
            else if (!std::isfinite(rho)) what << "a non-finite density";
            else if (rho < 0.5 * rho0 || rho > 1.5 * rho0)
                what << "a density of " << rho << " kg/m^3 (" << rho / rho0 << " rho0; the bounds are 0.5 and 1.5 rho0)";
            else if (fluid && particles_.velocity[i].norm() > eos_.c0)
                what << "a speed of " << particles_.velocity[i].norm() << " m/s, above the sound speed c0 = " << eos_.c0
                     << " m/s";
            if (!what.str().empty()) {
                culprit = i;
                quantity = what.str();
            }
        }
        std::ostringstream message;
        message << "the run became unstable at time " << time << " (step " << step << "): particle " << particles_.id[culprit] << " of group '"
                << domain_.groups[static_cast<std::size_t>(particles_.group[culprit])].name << "' at ("
                << particles_.position[culprit].transpose() << ") has " << quantity << ".";
        message << writeLastGoodState() << " Reduce the timeStep factors in system/sphSchemes, or check the case.";
        throw FatalError(message.str());
    }

    // Writes the state kept by keepLastGoodState (unless its time directory exists) and says
    // where it is, for a FATAL ERROR that stops the run.
    std::string writeLastGoodState() const {
        std::ostringstream message;
        const std::string name = timeName(lastGood_.time, control_.settings().timeFormat, control_.settings().timePrecision);
        if (lastGood_.size() > 0 && !std::filesystem::exists(options_.caseDir / name)) {
            writeState(lastGood_, name);
            message << " The last good state, time " << name << " (step " << lastGood_.step << "), is written to "
                    << name << "/.";
        } else if (lastGood_.size() > 0) {
            message << " The last good state, time " << name << ", is in " << name << "/.";
        }
        return message.str();
    }

    // Fluid particles outside the bounds of constant/domain (along the axes that are not
    // periodic), after each step (system/sphSchemes leavingParticles, doc/robustness.md):
    // `stop` ends the run with a FATAL ERROR naming the first of them, after writing the last
    // good state; `remove` drops them from every array (ids kept: ParticleSet::removeFlagged)
    // and rebuilds the neighbour list and the rates of the remaining state, as a restart from
    // the written state would (so a restart stays bit-exact): the symplectic scheme keeps its
    // a^n, which a restart reads back from dUdt.
    // `outside`: how many fluid particles are outside the domain (scanState), at least one.
    void handleLeavingParticles(double time, long step, std::size_t outside) {
        const std::size_t n = realCount_;
        std::size_t first = 0;
        while (!(particles_.isFluid[first] && isOutsideDomain(particles_.position[first]))) ++first;
        const auto text = [](const auto& x) {  // "(0.005 -0.02)"
            std::ostringstream out;
            out << '(';
            for (int d = 0; d < Dim; ++d) out << (d ? " " : "") << x[d];
            return out.str() + ')';
        };
        const std::string where = "particle " + std::to_string(particles_.id[first]) + " of group '" +
                                  domain_.groups[static_cast<std::size_t>(particles_.group[first])].name + "' at " +
                                  text(particles_.position[first]);
        if (settings_.scheme.leavingParticles == "stop") {
            std::ostringstream message;
            message << "a particle left the domain at time " << time << " (step " << step << "): " << where
                    << " is outside the bounds " << text(domain_.min) << " to " << text(domain_.max)
                    << " of constant/domain" << (outside > 1 ? " (with " + std::to_string(outside - 1) + " more)" : "")
                    << "." << writeLastGoodState()
                    << " Set leavingParticles remove; in system/sphSchemes to remove such particles, or enlarge the "
                       "domain in system/particlesDict.";
            throw FatalError(message.str(), settings_.scheme.leavingParticlesWhere, "leavingParticles");
        }
        std::vector<std::uint8_t> remove(n, 0);
        for (std::size_t i = 0; i < n; ++i) remove[i] = particles_.isFluid[i] && isOutsideDomain(particles_.position[i]);
        if (halo_.active()) halo_.removeGhosts(particles_);
        const std::size_t removed = particles_.removeFlagged(remove);
        realCount_ = particles_.size();
        fluidCount_ -= removed;
        if (removedParticles_ == 0) firstRemovalTime_ = time;
        removedParticles_ += removed;
        if (++removalEvents_ <= 20)
            log_ << "    Removed " << removed << " particle(s) outside the domain at time " << time << " (step " << step
                 << "), e.g. " << where << "; " << removedParticles_ << " removed so far"
                 << (removalEvents_ == 20 ? " (further removals are counted at End only)" : "") << "\n";
        const std::vector<Vector> acceleration = integrator_ == Integrator::symplectic ? particles_.acceleration
                                                                                         : std::vector<Vector>{};
        listStale_ = true;  // the indices changed
        rebuildNeighbours(-1);
        evaluateRates();
        if (integrator_ == Integrator::symplectic) {
            std::copy(acceleration.begin(), acceleration.end(), particles_.acceleration.begin());
            maxAcceleration_ = fluidMaxNorm(particles_.acceleration);
        }
    }

    bool isOutsideDomain(const Vector& x) const {
        for (int d = 0; d < Dim; ++d)
            if (!periodicAxis_[static_cast<std::size_t>(d)] && (x[d] < domain_.min[d] || x[d] > domain_.max[d]))
                return true;
        return false;  // a non-finite position compares false: inspectState reports it
    }

    // A fluid particle inside a wall's solid (criterion: fluidInsideWalls, Interaction.hpp)
    // is reported, not fatal: the run may recover, and the user decides.
    void checkWallCrossings() {
        ++crossingChecks_;
        const WallCrossings crossings = fluidInsideWalls(particles_, neighbours_, domain_.spacing);
        if (crossings.count == 0) return;
        ++crossingReports_;
        maxCrossings_ = std::max(maxCrossings_, crossings.count);
        const std::size_t i = crossings.first;
        log_ << "--> WARNING: " << crossings.count << " fluid particle(s) inside a wall at time " << control_.time()
             << " (e.g. particle " << particles_.id[i] << " at (" << particles_.position[i].transpose() << "))\n";
    }

    void write() {
        const PhaseTimes::Scope timing = phaseTimes_.time(Phase::output);
        const std::string name = timeName(control_.time(), control_.settings().timeFormat, control_.settings().timePrecision);
        writeState(snapshot(), name);
        log_ << "    Writing " << name << "\n";
    }

    void writeState(const Snapshot& state, const std::string& name) const {
        FieldWriteOptions fieldOptions;
        fieldOptions.format = control_.settings().writeFormat;
        fieldOptions.precision = control_.settings().writePrecision;
        fieldOptions.location = name;
        TimeDirectoryWriter writer(options_.caseDir, name, fieldOptions);
        // The files are independent: the threads write them at once, the largest first (a
        // write's time is mostly the kernel's copy of the bytes into the page cache). An error
        // in one (disk full) is rethrown after the others finish, and nothing is committed.
        std::vector<std::function<void()>> files = {
            [&] { writer.writeVector("positions", state.position); },
            [&] { writer.writeVector("U", state.velocity); },
            [&] { writer.writeScalar("rho", state.density); },
            [&] { writer.writeScalar("p", state.pressure); },
            [&] { writer.writeScalar("mass", state.mass); },
            [&] { writer.writeLabel("group", state.group); },
            [&] { writer.writeLabel("id", state.id); }};
        if (integrator_ == Integrator::symplectic)
            files.insert(files.begin() + 2, [&] { writer.writeVector("dUdt", state.acceleration); });
        std::vector<std::exception_ptr> errors(files.size());
#pragma omp parallel for schedule(dynamic, 1)
        for (std::size_t f = 0; f < files.size(); ++f) {
            try {
                files[f]();
            } catch (...) {
                errors[f] = std::current_exception();
            }
        }
        for (const std::exception_ptr& error : errors)
            if (error) std::rethrow_exception(error);
        writer.commit(TimeState{state.time, state.deltaT, state.step});
    }

    const SolverOptions& options_;
    const Domain& domain_;
    const CaseSettings& settings_;
    const BoundaryProperties& boundaries_;
    TimeControl& control_;
    std::ostream& log_;
    Kernel kernel_;
    EquationOfState eos_;
    SurfaceForces<Dim, Kernel> surface_;
    InteractionParameters parameters_;
    std::vector<Vector> densityGradient_;  // antuono's pre-pass, recomputed every step
    Vector gravity_ = Vector::Zero();
    Vector bodyAcceleration_ = Vector::Zero();  // gravity + constant/bodyForce, on the fluid
    std::vector<Vector> viscousWallVelocity_;    // u_w of the laminar term (generalized walls)
    PeriodicHalo<Dim> halo_;
    std::size_t realCount_ = 0;                  // the particles before the periodic ghosts
    ParticleSet<Dim> particles_;
    CellList<Dim> cells_{2};  // half-support cells: fewer candidates (search/CellList.hpp)
    NeighbourList neighbours_;
    NeighbourList bothSidesNeighbours_;  // the gathering surface models only
    bool generalizedWall_ = false;
    bool summationDensity_ = false;
    bool laminarViscosity_ = false;
    bool shifting_ = false;
    bool correctedPressureGradient_ = false;
    std::vector<Eigen::Matrix<Real, Dim, Dim>> gradientCorrection_;  // L_i (KernelCorrection.hpp), every stage
    std::uint64_t neighbourBuilds_ = 0;         // lists of neighbours_ so far (searched or refreshed)
    Real listSkin_ = 0;                          // m; 0: searched every step
    Real listRadius_ = 0;                        // the support and the skin
    std::vector<Vector> listPositions_;          // the positions of the last search (skin)
    bool listStale_ = true;                      // searched again at the next evaluation (skin)
    bool listForWrite_ = false;                  // this step's state is written (skin)
    std::uint64_t listSearches_ = 0, listRefreshes_ = 0;
    std::uint64_t gradientCorrectionList_ = 0;  // the build gradientCorrection_ was computed with (0: none)
    std::vector<Vector> shift_;                  // particle shifting of the next drift (ParticleShifting.hpp)
    ShiftingSurface<Dim> shiftingSurface_;       // its free-surface detection (freeSurface yes)
    bool movingWalls_ = false;
    bool acceleratingWalls_ = false;
    bool rotatingWalls_ = false;
    double stageTime_ = 0;                       // the time of the walls' positions (advanceWalls)
    std::vector<Vector> wallAcceleration_;       // a_w per particle, accelerating walls only
    std::vector<Eigen::Matrix<Real, 3, 1>> groupAngularVelocity_;  // Omega per group, rotating walls only
    Integrator integrator_ = Integrator::symplectic;
    // The start of a two-stage step (rk2, predictorCorrector).
    struct StartState {
        std::vector<Vector> position, velocity, acceleration;
        std::vector<Real> density, densityRate;
    } start_;
    std::vector<Vector> restartAcceleration_;  // dUdt read from the start time, until used
    std::size_t fluidCount_ = 0;
    std::size_t crossingChecks_ = 0, crossingReports_ = 0, maxCrossings_ = 0;
    std::array<bool, Dim> periodicAxis_{};
    std::size_t removedParticles_ = 0, removalEvents_ = 0;  // leavingParticles remove
    double firstRemovalTime_ = 0;
    double maxSpeed_ = 0, maxAcceleration_ = 0, lastDeltaT_ = 0;
    long stepsRun_ = 0;
    bool writeNow_ = false;
    std::optional<ControlDictWatcher> watcher_;
    mutable Snapshot snapshot_;
    Snapshot lastGood_;
    PhaseTimes phaseTimes_;
    mutable long snapshotStep_ = -1;
};

template <int Dim, class Kernel>
int runWith(const SolverOptions& options, const Domain& domain, const CaseSettings& settings,
             const BoundaryProperties& boundaries, TimeControl& control, Snapshot& initial,
             double soundSpeed, std::ostream& log, StepObserver* observer, const SurfaceTensionSettings& surface,
             const WettingSettings& wetting) {
    TimeLoop<Dim, Kernel> loop(options, domain, settings, boundaries, control, initial, soundSpeed, log, surface,
                               wetting);
    initial = Snapshot{};  // the loop has its own copy: the start state's memory is not held for the run
    return loop.run(observer);
}

}  // namespace

int runSolver(const SolverOptions& options, std::ostream& log) {
    const std::filesystem::path& caseDir = options.caseDir;
    const Dictionary controlDict = Dictionary::readFile(caseDir / "system" / "controlDict");
    const TimeControlSettings timeSettings = readTimeControlSettings(controlDict);
    const Domain domain = readDomainFile(caseDir / "constant" / "domain");
    const CaseSettings settings = readCaseSettings(caseDir);
    const BoundaryProperties boundaries = readCaseBoundaryProperties(caseDir, domain);
    const SurfaceTensionSettings surface = readSurfaceProperties(caseDir);  // none without the file
    const WettingSettings wetting = readCaseWetting(caseDir, domain);      // none without the file
#ifdef MENISCUS_NO_SURFACE_FORCES
    if (surface.model != SurfaceTensionModel::none || wetting.enabled())
        throw FatalError("this meniscus was built without surface tension and adhesion "
                         "(cmake -DMENISCUS_SURFACE_TENSION=OFF, for benchmarks only): rebuild with the default",
                         {(caseDir / "constant" / "surfaceProperties").string(), 0}, "surfaceTension");
#endif

    if (!options.dryRun)
        for (const std::string& line : recoverInterruptedWrites(caseDir)) log << "Recovery: " << line << "\n";
    std::vector<double> existingTimes;
    const auto directories = findTimeDirectories(caseDir);
    for (const auto& directory : directories) existingTimes.push_back(directory.time);
    TimeControl control(timeSettings, existingTimes);

    const TimeDirectoryInfo* start = nullptr;
    for (const auto& directory : directories)
        if (std::abs(directory.time - control.startTime()) <= 1e-12 * std::max(1.0, std::abs(directory.time)))
            start = &directory;
    if (!start) {
        // Point at the entry that chose the start time: startTime when startFrom asks for it,
        // otherwise startFrom itself.
        const Entry* choice = controlDict.findEntry("startFrom");
        if (timeSettings.startFrom == StartFrom::StartTime && controlDict.findEntry("startTime"))
            choice = controlDict.findEntry("startTime");
        std::string existing;
        for (const auto& directory : directories) existing += (existing.empty() ? "" : " ") + directory.name;
        throw FatalError("no time directory for the start time " + timeName(control.startTime()) + " in " +
                             caseDir.string() +
                             (existing.empty() ? std::string("; there is no time directory: run meniscusGen first")
                                               : "; the time directories are: " + existing),
                         choice ? choice->where() : SourceLocation{(caseDir / "system" / "controlDict").string(), 0},
                         choice ? choice->keyword() : "startFrom");
    }
    log << "Starting from time " << start->name << "\n";
    Snapshot initial = readTimeDirectory(start->path, domain);
    if (initial.idsFromFileOrder)
        log << "Particle ids: " << start->name << "/id is absent (a case written before ids); the particles are "
            << "numbered in file order, 0 to " << initial.size() - 1 << ", and the ids are written from now on\n";
    if (std::filesystem::exists(start->path / "uniform" / "time")) {
        const TimeState state = readTimeState(start->path / "uniform" / "time");
        control.setStartStep(state.step);
    }

    const double soundSpeed =
        soundSpeedFor(settings.transport,
                      start == &directories.front() ? initial : readTimeDirectory(directories.front().path, domain),
                      settings.gravity, domain.spacing, log);

    RunInfo info{caseDir, start->name, domain};
    std::unique_ptr<StepObserver> observer = options.makeObserver ? options.makeObserver(info) : nullptr;
    if (options.dryRun) {
        log << "Dry run: the case is complete and valid; " << initial.size() << " particles, "
            << domain.dimensions << "D, kernel " << settings.scheme.kernel << ", endTime "
            << timeSettings.endTime << "\n";
        return 0;
    }

    // One TimeLoop instantiation per dimension and kernel (sph/Kernels.hpp, visitKernel).
    int status = 0;
    const auto run = [&]<int Dim>() {
        visitKernel<Dim>(settings.scheme.kernel, [&]<class Kernel>(std::type_identity<Kernel>) {
            status = runWith<Dim, Kernel>(options, domain, settings, boundaries, control, initial, soundSpeed, log,
                                          observer.get(), surface, wetting);
        });
    };
    if (domain.dimensions == 2) run.operator()<2>();
    else run.operator()<3>();
    return status;
}

}  // namespace meniscus
