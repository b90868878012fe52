// Micro-benchmarks of the neighbour search (issue 3 item 7): the cell-list build, the
// neighbour-list build, the density and force sweeps of sph/Interaction.hpp from the stored
// list, and the same sweeps with the neighbours found on the fly (OnTheFlySweeps.hpp), on
// particle sets made by the generator of src/particles:
//   damBreak2D_10k   2D dam break (water 1 x 2 m in a 4 x 3 m tank, 3 wall layers), dx = 0.015
//   damBreak2D_100k  the same at dx = 0.0045
//   damBreak3D_100k  3D: water 0.4 x 0.4 x 0.4 m in a 0.8 x 0.4 x 0.5 m tank, dx = 0.0095
//                    (129 024 particles, 74 088 fluid)
// and *_shuffled variants in random particle order (what re-ordering by cell saves at most).
// With MENISCUS_BENCH_CASE=DIR, also the states written in DIR's time directories by a
// dam-break run (the solver writes the particles in its memory order): Step_List on each as
// written and re-sorted by cell, i.e. the cost of the order `step` steps after the last sort.
// The fluid is jittered by up to 0.1 dx and given random velocities of up to 1 m/s per
// component (so that the artificial viscosity branch goes both ways), at hydrostatic
// density; the scheme is the dam-break tutorial's: Wendland C2, h = 1.3 dx, continuity
// density with Molteni-Colagrossi diffusion (delta 0.1), artificial viscosity (alpha 0.02),
// dynamic walls.
//
// Times: wall-clock (real_time, what items_per_second is computed from) and the CPU time of
// the whole process (cpu_time: all threads; with 1 thread the work itself, which is less
// sensitive to other processes on a shared machine than the wall-clock time).
// items_per_second is particles per second of the operation; for Step_* (cell list + search
// + density sweep + force sweep, i.e. the neighbour work of one solver step) it is
// particle-steps per second. Threads: OMP_NUM_THREADS. Run with --benchmark_filter=REGEX,
// --benchmark_repetitions=5; benchmarks/runNeighbourSearch.sh runs the set that
// benchmarks/results/neighbourSearch.md reports.

#include "HalfListSweeps.hpp"
#include "OnTheFlySweeps.hpp"

#include "core/Error.hpp"
#include "fields/TimeDirectory.hpp"
#include "particles/Domain.hpp"
#include "particles/HydrostaticInitialisation.hpp"
#include "particles/ParticleGenerator.hpp"
#include "particles/ParticleSet.hpp"
#include "search/CellList.hpp"
#include "search/NeighbourList.hpp"
#include "search/OnTheFlyNeighbours.hpp"
#include "sph/CaseState.hpp"
#include "sph/EquationOfState.hpp"
#include "sph/Interaction.hpp"
#include "sph/Kernels.hpp"
#include "sph/SoundSpeed.hpp"
#include "sph/SphSettings.hpp"

#include <benchmark/benchmark.h>
#include <malloc.h>
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <functional>
#include <map>
#include <memory>
#include <new>
#include <numeric>
#include <random>
#include <string>
#include <utility>
#include <vector>

// Live heap bytes, to measure what a stored neighbour list holds (capacity included).
namespace {
std::atomic<std::int64_t> liveBytes{0};
void* countedAllocation(std::size_t size) {
    void* p = std::malloc(size ? size : 1);
    if (!p) throw std::bad_alloc();
    liveBytes.fetch_add(static_cast<std::int64_t>(malloc_usable_size(p)), std::memory_order_relaxed);
    return p;
}
void countedFree(void* p) noexcept {
    if (!p) return;
    liveBytes.fetch_sub(static_cast<std::int64_t>(malloc_usable_size(p)), std::memory_order_relaxed);
    std::free(p);
}
}  // namespace
void* operator new(std::size_t size) { return countedAllocation(size); }
void* operator new[](std::size_t size) { return countedAllocation(size); }
void operator delete(void* p) noexcept { countedFree(p); }
void operator delete[](void* p) noexcept { countedFree(p); }
void operator delete(void* p, std::size_t) noexcept { countedFree(p); }
void operator delete[](void* p, std::size_t) noexcept { countedFree(p); }

namespace meniscus::bench {
namespace {

struct SceneSpec {
    std::string name;
    int dimensions;
    double spacing;
    bool shuffled;
    // A written state instead of the generator: a time directory of a dam-break run, in the
    // order the solver wrote it (its order in memory: sorted by cell `step` steps earlier, if
    // the run never re-sorted), or re-sorted by cell (sorted).
    std::filesystem::path caseDir = {}, timeDir = {};
    bool sorted = false;
    long step = 0;
};

const std::vector<SceneSpec>& sceneSpecs() {
    static const std::vector<SceneSpec> specs{
        {"damBreak2D_10k", 2, 0.015, false},  {"damBreak2D_100k", 2, 0.0045, false},
        {"damBreak3D_100k", 3, 0.0095, false}, {"damBreak2D_10k_shuffled", 2, 0.015, true},
        {"damBreak2D_100k_shuffled", 2, 0.0045, true}, {"damBreak3D_100k_shuffled", 3, 0.0095, true},
    };
    return specs;
}

// The time directories of a case (name: case@time, and case@time_sorted re-sorted by cell).
std::vector<SceneSpec> caseSpecs(const std::filesystem::path& caseDir) {
    const Domain domain = readDomainFile(caseDir / "constant" / "domain");
    const CaseSettings settings = readCaseSettings(caseDir);
    if (settings.scheme.kernel != WendlandC2<2>::name || settings.scheme.walls != "dynamic" ||
        settings.scheme.densityDiffusion != "molteniColagrossi" || settings.scheme.viscosity != "artificial")
        throw FatalError(caseDir.string() + ": the benchmark runs the dam-break scheme (wendlandC2, dynamic "
                         "walls, molteniColagrossi, artificial viscosity)");
    std::vector<SceneSpec> specs;
    const std::string name = std::filesystem::absolute(caseDir).lexically_normal().filename().string();
    for (const auto& directory : findTimeDirectories(caseDir)) {
        long step = 0;
        if (std::filesystem::exists(directory.path / "uniform" / "time"))
            step = readTimeState(directory.path / "uniform" / "time").step;
        for (bool sorted : {false, true})
            specs.push_back({name + "@" + directory.name + (sorted ? "_sorted" : ""), domain.dimensions,
                             domain.spacing, false, caseDir, directory.path, sorted, step});
    }
    return specs;
}

constexpr double hOverDx = 1.3;
constexpr double rho0 = 1000;
constexpr double g = 9.81;

template <int Dim>
struct Scene {
    using Vector = Eigen::Matrix<double, Dim, 1>;
    using Kernel = WendlandC2<Dim>;
    using Weight = decltype(gradientWeight(std::declval<const Kernel&>()));

    explicit Scene(const SceneSpec& spec);
    Scene(const SceneSpec& spec, const CaseSettings& settings, const Domain& domain, const Snapshot& state,
          double c0);

    Kernel kernel;
    InteractionParameters parameters;
    Vector gravity = Vector::Zero();
    ParticleSet<Dim> particles;
    CellList<Dim> cells{2};  // half-support cells, as the solver
    NeighbourList neighbours;
    NeighbourList onceList;  // the solver's storage: each pair once (PairStorage::once)
    HalfNeighbourList half;  // the prototype of HalfListSweeps.hpp
    ThreadCopies<double> halfRates;
    ThreadCopies<Vector> halfAccelerations;
    double halfDifference = -1;        // largest |half - list| relative to the largest |value|
    double halfListBytesPerParticle = 0;
    std::size_t fluidCount = 0;
    double pairsPerParticle = 0;
    double listBytesPerParticle = 0;  // heap held by a NeighbourList, capacity included
    double listMinimumBytesPerParticle = 0;  // 4 + sizeof(PairWeight) bytes per pair, 4 + 4 per particle
    // Largest |on-the-fly - list| over all particles, relative to the largest |value|;
    // negative until checked.
    double densityRateDifference = -1, accelerationDifference = -1, directDifference = -1;

    double support() const { return kernel.support(); }
    Weight weight() const { return gradientWeight(kernel); }
    BufferedSearch<Dim, Weight> buffered() const {
        return {OnTheFlyNeighbours<Dim, Weight>(cells, particles.position, support(), particles.isFluid.data(),
                                                weight())};
    }
    DirectSearch<Dim, Weight> direct() const {
        return {cells, particles.position, support() * support(), particles.isFluid.data(), weight()};
    }

    void buildList() {
        neighbours.build(cells, particles.position, support(), particles.isFluid.data(), weight());
    }
    // The list the solver builds (Solver.cpp, rebuildNeighbours): each pair once.
    void buildOnceList() {
        onceList.build(cells, particles.position, support(), particles.isFluid.data(), weight(), 0,
                       PairStorage::once);
    }
    // The sweeps as the solver calls them for the dam break (Solver.cpp, advanceDensity and
    // updateAccelerations: dynamic walls, diffusion, artificial viscosity).
    void densityFromList() { densityRates<Dim, DensityDiffusionModel::molteniColagrossi, WallDensity::continuity>(particles, neighbours, parameters); }
    MotionBounds forcesFromList() { return accelerations<Dim, true>(particles, neighbours, parameters, gravity); }
    template <class Search>
    void densityOnTheFly(const Search& search) {
        densityRatesOnTheFly<Dim, DensityDiffusionModel::molteniColagrossi, WallDensity::continuity>(particles, search, parameters);
    }
    template <class Search>
    MotionBounds forcesOnTheFly(const Search& search) {
        return accelerationsOnTheFly<Dim, true>(particles, search, parameters, gravity);
    }

    void buildHalfList(bool forward = true) {
        half.build(cells, particles.position, support(), particles.isFluid.data(), weight(), forward);
    }
    void densityFromHalfList() { densityRatesHalf<Dim>(particles, half, parameters, halfRates); }
    MotionBounds forcesFromHalfList() {
        return accelerationsHalf<Dim>(particles, half, parameters, gravity, halfAccelerations);
    }

    // A Verlet list with a skin of `percent` of the support (NeighbourList::refresh; the
    // solver's neighbourListSkin): its own cells (half of the widened radius), the list, and the
    // sweeps' largest difference from the solver's list without a skin (onceList) after a
    // refresh, relative to the largest value.
    struct SkinList {
        CellList<Dim> cells{2};
        NeighbourList list;
        double pairsPerParticle = 0;
        double difference = -1;
    };
    std::map<int, SkinList> skinLists;
    double oncePairsPerParticle = 0;
    SkinList& skinList(int percent);
    void buildSkinList(SkinList& skin, int percent) {
        skin.cells.build(particles.position);
        skin.list.build(skin.cells, particles.position, support(), particles.isFluid.data(), weight(), 0,
                        PairStorage::once, support() * 0.01 * percent);
    }
    void refreshSkinList(SkinList& skin) { skin.list.template refresh<Dim>(particles.position, support(), weight()); }
    // The solver's sweeps (PairStorage::once) on the list given.
    void densityFrom(const NeighbourList& list) {
        densityRates<Dim, DensityDiffusionModel::molteniColagrossi, WallDensity::continuity>(particles, list, parameters);
    }
    MotionBounds forcesFrom(const NeighbourList& list) { return accelerations<Dim, true>(particles, list, parameters, gravity); }

    void check();
    // Search bounds, the order, the list's memory, the check.
    void finish(const Vector& lower, const Vector& upper, bool shuffle, bool sort, std::mt19937& random);
};

template <int Dim>
Scene<Dim>::Scene(const SceneSpec& spec) : kernel(hOverDx * spec.spacing) {
    GeneratorSettings settings;
    settings.dimensions = Dim;
    settings.spacing = spec.spacing;
    settings.defaultLayers = static_cast<int>(std::ceil(Kernel::supportFactor * hOverDx - 1e-9));
    Eigen::Vector3d gravity3, domainMin, domainMax;
    double height;
    if constexpr (Dim == 2) {
        settings.regions.push_back({"water", RegionKind::fluid, Box{{0, 0, 0}, {1, 2, 0}}, {}});
        settings.regions.push_back(
            {"tank", RegionKind::wall, BoxShell{{0, 0, 0}, {4, 3, 0}, std::nullopt, {BoxFace::yMax}}, {}});
        gravity3 = {0, -g, 0};
        domainMin = {-0.1, -0.1, 0};
        domainMax = {4.1, 3.5, 0};
        height = 2;
    } else {
        settings.regions.push_back({"water", RegionKind::fluid, Box{{0, 0, 0}, {0.4, 0.4, 0.4}}, {}});
        settings.regions.push_back(
            {"tank", RegionKind::wall, BoxShell{{0, 0, 0}, {0.8, 0.4, 0.5}, std::nullopt, {BoxFace::zMax}}, {}});
        gravity3 = {0, 0, -g};
        domainMin = {-0.05, -0.05, -0.05};
        domainMax = {0.85, 0.45, 0.6};
        height = 0.4;
    }
    const GeneratedParticles generated = generateParticles(settings);
    // c0 = 10 sqrt(2 g H): ten times the largest speed of the collapse.
    const double c0 = 10.0 * std::sqrt(2.0 * g * height);
    const EquationOfState eos(EquationOfStateModel::tait, rho0, c0, 7);
    const InitialState initial =
        hydrostaticState(generated, gravity3, rho0, [&eos](double p) { return eos.density(p); });

    const std::size_t n = generated.size();
    particles.resize(n);
    std::mt19937 random(2024);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
        const bool fluid = generated.groupKinds[static_cast<std::size_t>(generated.group[i])] == RegionKind::fluid;
        particles.position[i] = generated.positions[i].template head<Dim>();
        particles.isFluid[i] = fluid;
        particles.group[i] = generated.group[i];
        particles.density[i] = initial.density[i];
        particles.mass[i] = initial.mass[i];
        particles.pressure[i] = eos.pressure(initial.density[i]);
        if (fluid) {
            ++fluidCount;
            for (int d = 0; d < Dim; ++d) {
                particles.position[i][d] += 0.1 * spec.spacing * unit(random);
                particles.velocity[i][d] = unit(random);
            }
        }
    }
    gravity = gravity3.template head<Dim>();
    parameters.h = kernel.h;
    parameters.c0 = c0;
    parameters.artificialAlpha = 0.02;
    parameters.diffusionDelta = 0.1;
    finish(domainMin.template head<Dim>(), domainMax.template head<Dim>(), spec.shuffled, !spec.shuffled, random);
}

template <int Dim>
Scene<Dim>::Scene(const SceneSpec& spec, const CaseSettings& settings, const Domain& domain,
                  const Snapshot& state, double c0)
    : kernel(settings.scheme.hOverDx * domain.spacing) {
    const std::size_t n = state.size();
    particles.resize(n);
    const EquationOfState eos = equationOfStateFor(settings.transport, c0);
    for (std::size_t i = 0; i < n; ++i) {
        particles.position[i] = state.position[i].template head<Dim>();
        particles.velocity[i] = state.velocity[i].template head<Dim>();
        particles.density[i] = state.density[i];
        particles.mass[i] = state.mass[i];
        particles.group[i] = state.group[i];
        particles.isFluid[i] = state.isFluid[i];
        particles.pressure[i] = eos.pressure(state.density[i]);
        fluidCount += state.isFluid[i];
    }
    gravity = settings.gravity.template head<Dim>();
    parameters.h = kernel.h;
    parameters.c0 = c0;
    parameters.artificialAlpha = settings.scheme.artificialAlpha;
    parameters.diffusionDelta = settings.scheme.densityDiffusionDelta;
    std::mt19937 random(2024);
    finish(domain.min.template head<Dim>(), domain.max.template head<Dim>(), false, spec.sorted, random);
}

template <int Dim>
void Scene<Dim>::finish(const Vector& domainLower, const Vector& domainUpper, bool shuffle, bool sort,
                        std::mt19937& random) {
    const std::size_t n = particles.size();
    // The solver's search region: the domain and the particles, widened by one support.
    Vector lower = domainLower, upper = domainUpper;
    for (const Vector& x : particles.position) {
        lower = lower.cwiseMin(x);
        upper = upper.cwiseMax(x);
    }
    cells.setBounds(lower - Vector::Constant(support()), upper + Vector::Constant(support()), support());
    cells.build(particles.position);
    if (shuffle) {
        std::vector<std::uint32_t> order(n);
        std::iota(order.begin(), order.end(), 0u);
        std::shuffle(order.begin(), order.end(), random);
        particles.reorder(order, neighbours.scratch());
    } else if (sort) {
        particles.reorder(cells.cellOrder(), neighbours.scratch());  // as the solver's sorting steps
    }
    cells.build(particles.position);

    const std::int64_t before = liveBytes.load();
    {
        NeighbourList list;
        list.build(cells, particles.position, support(), particles.isFluid.data(), weight());
        listBytesPerParticle = double(liveBytes.load() - before) / double(n);
        std::size_t pairs = 0;
        for (std::size_t i = 0; i < n; ++i) pairs += list.of(i).count;
        pairsPerParticle = double(pairs) / double(n);
        listMinimumBytesPerParticle = double(4 + sizeof(PairWeight)) * pairsPerParticle + 8.0;
    }
    buildList();
    {
        const std::int64_t beforeHalf = liveBytes.load();
        HalfNeighbourList list;
        list.build(cells, particles.position, support(), particles.isFluid.data(), weight());
        halfListBytesPerParticle = double(liveBytes.load() - beforeHalf) / double(n);
    }
    buildHalfList();
    check();
}

template <class Vector>
double relativeDifference(const std::vector<Vector>& a, const std::vector<Vector>& b) {
    double difference = 0, scale = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        difference = std::max(difference, double((a[i] - b[i]).cwiseAbs().maxCoeff()));
        scale = std::max(scale, double(a[i].cwiseAbs().maxCoeff()));
    }
    return scale > 0 ? difference / scale : difference;
}
double relativeDifference(const std::vector<double>& a, const std::vector<double>& b) {
    double difference = 0, scale = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        difference = std::max(difference, std::abs(a[i] - b[i]));
        scale = std::max(scale, std::abs(a[i]));
    }
    return scale > 0 ? difference / scale : difference;
}

// The on-the-fly sweeps against Interaction.hpp's from the stored list.
template <int Dim>
void Scene<Dim>::check() {
    densityFromList();
    forcesFromList();
    const std::vector<double> listRate = particles.densityRate;
    const std::vector<Vector> listAcceleration = particles.acceleration;
    densityOnTheFly(buffered());
    forcesOnTheFly(buffered());
    densityRateDifference = relativeDifference(listRate, particles.densityRate);
    accelerationDifference = relativeDifference(listAcceleration, particles.acceleration);
    densityOnTheFly(direct());
    forcesOnTheFly(direct());
    directDifference = std::max(relativeDifference(listRate, particles.densityRate),
                                relativeDifference(listAcceleration, particles.acceleration));
    densityFromHalfList();
    forcesFromHalfList();
    halfDifference = std::max(relativeDifference(listRate, particles.densityRate),
                              relativeDifference(listAcceleration, particles.acceleration));
}

template <int Dim>
typename Scene<Dim>::SkinList& Scene<Dim>::skinList(int percent) {
    auto [slot, added] = skinLists.try_emplace(percent);
    SkinList& skin = slot->second;
    if (!added) return skin;
    Vector lower = particles.position.front(), upper = lower;
    for (const Vector& x : particles.position) {
        lower = lower.cwiseMin(x);
        upper = upper.cwiseMax(x);
    }
    const double radius = support() * (1 + 0.01 * percent);
    skin.cells.setBounds(lower - Vector::Constant(radius), upper + Vector::Constant(radius), radius);
    buildSkinList(skin, percent);
    std::size_t pairs = 0, oncePairs = 0;
    buildOnceList();
    for (std::size_t i = 0; i < particles.size(); ++i) {
        pairs += skin.list.held(i);
        oncePairs += onceList.of(i).count;
    }
    skin.pairsPerParticle = double(pairs) / double(particles.size());
    oncePairsPerParticle = double(oncePairs) / double(particles.size());
    // The refreshed list must give the solver's sums: the same pairs within the support, in
    // another order.
    refreshSkinList(skin);
    densityFrom(onceList);
    forcesFrom(onceList);
    const std::vector<double> rate = particles.densityRate;
    const std::vector<Vector> acceleration = particles.acceleration;
    densityFrom(skin.list);
    forcesFrom(skin.list);
    skin.difference = std::max(relativeDifference(rate, particles.densityRate),
                               relativeDifference(acceleration, particles.acceleration));
    return skin;
}

template <int Dim>
Scene<Dim>& scene(const SceneSpec& spec) {
    static std::map<std::string, std::unique_ptr<Scene<Dim>>> scenes;
    auto& slot = scenes[spec.name];
    if (!slot) {
        if (spec.caseDir.empty()) {
            slot = std::make_unique<Scene<Dim>>(spec);
        } else {
            const Domain domain = readDomainFile(spec.caseDir / "constant" / "domain");
            const CaseSettings settings = readCaseSettings(spec.caseDir);
            // c0 from the first time directory, as the solver chooses it (Solver.cpp).
            const auto directories = findTimeDirectories(spec.caseDir);
            const Snapshot first = readTimeDirectory(directories.front().path, domain);
            const double c0 = settings.transport.autoSoundSpeed
                                  ? chooseSoundSpeed(settings.transport, first.position, first.isFluid,
                                                     settings.gravity, domain.spacing)
                                        .c0
                                  : settings.transport.c0;
            slot = std::make_unique<Scene<Dim>>(spec, settings, domain, readTimeDirectory(spec.timeDir, domain), c0);
        }
    }
    return *slot;
}

// Round-off only: the sums are the same terms in the same order, so 0 is expected.
constexpr double tolerance = 1e-12;

template <int Dim>
void setCounters(benchmark::State& state, const Scene<Dim>& s) {
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(s.particles.size()));
    state.counters["particles"] = double(s.particles.size());
    state.counters["fluid"] = double(s.fluidCount);
    state.counters["threads"] = omp_get_max_threads();
    state.counters["onTheFlyDifference"] =
        std::max({s.densityRateDifference, s.accelerationDifference, s.directDifference});
}

template <int Dim>
bool checked(benchmark::State& state, const Scene<Dim>& s) {
    if (s.densityRateDifference > tolerance || s.accelerationDifference > tolerance ||
        s.directDifference > tolerance) {
        state.SkipWithError("on-the-fly sweeps differ from Interaction.hpp's (OnTheFlySweeps.hpp out of date?)");
        return false;
    }
    return true;
}

template <int Dim>
void registerScene(const SceneSpec& spec) {
    using S = Scene<Dim>;
    const auto add = [&spec](const std::string& what, std::function<void(benchmark::State&, S&)> body) {
        benchmark::internal::Benchmark* b = benchmark::RegisterBenchmark((what + "/" + spec.name).c_str(),
                                     [spec, body](benchmark::State& state) {
                                         S& s = scene<Dim>(spec);
                                         if (!checked(state, s)) return;
                                         body(state, s);
                                         setCounters(state, s);
                                     });
        b->UseRealTime()->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);
        // A fixed number of iterations, for counting instructions under valgrind: the cost of
        // one iteration is the difference between two runs with different counts.
        if (const char* iterations = std::getenv("MENISCUS_BENCH_ITERATIONS"))
            b->Iterations(std::stoll(iterations));
    };
    if (!spec.caseDir.empty()) {
        // A written state: only what the particle order changes, the list and its sweeps.
        add("Step_List", [step = spec.step](benchmark::State& state, S& s) {
            for (auto _ : state) {
                s.cells.build(s.particles.position);
                s.buildList();
                s.densityFromList();
                benchmark::DoNotOptimize(s.forcesFromList());
            }
            state.counters["step"] = double(step);
        });
        return;
    }
    add("CellListBuild", [](benchmark::State& state, S& s) {
        for (auto _ : state) s.cells.build(s.particles.position);
    });
    // Re-ordering by cell and re-binning (the extra work of a sorting step); not on the
    // shuffled scenes, which it would sort.
    if (!spec.shuffled)
        add("SortByCell", [](benchmark::State& state, S& s) {
            for (auto _ : state) {
                s.particles.reorder(s.cells.cellOrder(), s.neighbours.scratch());
                s.cells.build(s.particles.position);
            }
        });
    add("NeighbourListBuild", [](benchmark::State& state, S& s) {
        for (auto _ : state) s.buildList();
        state.counters["pairsPerParticle"] = s.pairsPerParticle;
        state.counters["listBytesPerParticle"] = s.listBytesPerParticle;
        state.counters["listMinBytesPerParticle"] = s.listMinimumBytesPerParticle;
    });
    add("NeighbourListBuildOnce", [](benchmark::State& state, S& s) {
        for (auto _ : state) s.buildOnceList();
    });
    // The solver's sweeps (each pair once), and a Verlet list's work (NeighbourList::refresh) with
    // skins of 5%, 10% and 20% of the support: the search (cells and list), the refresh of every
    // step, and the solver's sweeps over the refreshed list (the pairs within the support).
    add("DensitySweep_Once", [](benchmark::State& state, S& s) {
        s.buildOnceList();
        for (auto _ : state) s.densityFrom(s.onceList);
    });
    add("ForceSweep_Once", [](benchmark::State& state, S& s) {
        s.buildOnceList();
        for (auto _ : state) benchmark::DoNotOptimize(s.forcesFrom(s.onceList));
    });
    for (const int percent : {5, 10, 20}) {
        const std::string skin = "_skin" + std::to_string(percent);
        const auto counters = [percent](benchmark::State& state, S& s) {
            typename S::SkinList& list = s.skinList(percent);
            state.counters["pairsPerParticle"] = list.pairsPerParticle;
            state.counters["oncePairsPerParticle"] = s.oncePairsPerParticle;
            state.counters["skinDifference"] = list.difference;
            if (list.difference > tolerance) state.SkipWithError("the refreshed skin list's sums differ from the solver's list");
        };
        add("SkinListBuild" + skin, [percent, counters](benchmark::State& state, S& s) {
            typename S::SkinList& list = s.skinList(percent);
            for (auto _ : state) s.buildSkinList(list, percent);
            counters(state, s);
        });
        add("SkinListRefresh" + skin, [percent, counters](benchmark::State& state, S& s) {
            typename S::SkinList& list = s.skinList(percent);
            for (auto _ : state) s.refreshSkinList(list);
            counters(state, s);
        });
        add("DensitySweep_Once" + skin, [percent, counters](benchmark::State& state, S& s) {
            typename S::SkinList& list = s.skinList(percent);
            for (auto _ : state) s.densityFrom(list.list);
            counters(state, s);
        });
        add("ForceSweep_Once" + skin, [percent, counters](benchmark::State& state, S& s) {
            typename S::SkinList& list = s.skinList(percent);
            for (auto _ : state) benchmark::DoNotOptimize(s.forcesFrom(list.list));
            counters(state, s);
        });
    }
    add("DensitySweep_List", [](benchmark::State& state, S& s) {
        for (auto _ : state) s.densityFromList();
    });
    add("ForceSweep_List", [](benchmark::State& state, S& s) {
        for (auto _ : state) benchmark::DoNotOptimize(s.forcesFromList());
    });
    add("DensitySweep_OnTheFly", [](benchmark::State& state, S& s) {
        const auto search = s.buffered();
        for (auto _ : state) s.densityOnTheFly(search);
    });
    add("ForceSweep_OnTheFly", [](benchmark::State& state, S& s) {
        const auto search = s.buffered();
        for (auto _ : state) benchmark::DoNotOptimize(s.forcesOnTheFly(search));
    });
    add("DensitySweep_Direct", [](benchmark::State& state, S& s) {
        const auto search = s.direct();
        for (auto _ : state) s.densityOnTheFly(search);
    });
    add("ForceSweep_Direct", [](benchmark::State& state, S& s) {
        const auto search = s.direct();
        for (auto _ : state) benchmark::DoNotOptimize(s.forcesOnTheFly(search));
    });
    // The neighbour work of one step: the cell list, then either one list build and two
    // sweeps from the list, or two sweeps that search on the fly.
    add("Step_List", [](benchmark::State& state, S& s) {
        for (auto _ : state) {
            s.cells.build(s.particles.position);
            s.buildList();
            s.densityFromList();
            benchmark::DoNotOptimize(s.forcesFromList());
        }
    });
    add("Step_OnTheFly", [](benchmark::State& state, S& s) {
        const auto search = s.buffered();
        for (auto _ : state) {
            s.cells.build(s.particles.position);
            s.densityOnTheFly(search);
            benchmark::DoNotOptimize(s.forcesOnTheFly(search));
        }
    });
    // The prototype: half list, sweeps that add to both particles (HalfListSweeps.hpp).
    add("HalfListBuild", [](benchmark::State& state, S& s) {
        for (auto _ : state) s.buildHalfList();
        state.counters["halfPairsPerParticle"] = double(s.half.pairs()) / double(s.particles.size());
        state.counters["halfListBytesPerParticle"] = s.halfListBytesPerParticle;
        state.counters["halfDifference"] = s.halfDifference;
    });
    add("HalfListBuildFullStencil", [](benchmark::State& state, S& s) {
        for (auto _ : state) s.buildHalfList(false);
        s.buildHalfList();
    });
    add("DensitySweep_HalfList", [](benchmark::State& state, S& s) {
        for (auto _ : state) s.densityFromHalfList();
    });
    add("ForceSweep_HalfList", [](benchmark::State& state, S& s) {
        for (auto _ : state) benchmark::DoNotOptimize(s.forcesFromHalfList());
    });
    add("Step_HalfList", [](benchmark::State& state, S& s) {
        for (auto _ : state) {
            s.cells.build(s.particles.position);
            s.buildHalfList();
            s.densityFromHalfList();
            benchmark::DoNotOptimize(s.forcesFromHalfList());
        }
        state.counters["halfDifference"] = s.halfDifference;
    });
    add("Step_Direct", [](benchmark::State& state, S& s) {
        const auto search = s.direct();
        for (auto _ : state) {
            s.cells.build(s.particles.position);
            s.densityOnTheFly(search);
            benchmark::DoNotOptimize(s.forcesOnTheFly(search));
        }
    });
}

}  // namespace
}  // namespace meniscus::bench

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    for (const auto& spec : meniscus::bench::sceneSpecs()) {
        if (spec.dimensions == 2) meniscus::bench::registerScene<2>(spec);
        else meniscus::bench::registerScene<3>(spec);
    }
    // MENISCUS_BENCH_CASE=DIR: every time directory of that case, as written and re-sorted.
    if (const char* caseDir = std::getenv("MENISCUS_BENCH_CASE")) {
        try {
            for (const auto& spec : meniscus::bench::caseSpecs(caseDir)) {
                if (spec.dimensions == 2) meniscus::bench::registerScene<2>(spec);
                else meniscus::bench::registerScene<3>(spec);
            }
        } catch (const meniscus::FatalError& error) {
            std::cerr << error.what() << "\n";
            return 1;
        }
    }
    benchmark::AddCustomContext("omp_threads", std::to_string(omp_get_max_threads()));
    const char* wait = std::getenv("OMP_WAIT_POLICY");
    benchmark::AddCustomContext("OMP_WAIT_POLICY", wait ? wait : "(unset)");
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
