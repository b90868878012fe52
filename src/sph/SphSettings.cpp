#include "sph/SphSettings.hpp"

#include "sph/DensityDiffusion.hpp"
#include "sph/Kernels.hpp"

namespace meniscus {

SchemeSettings readSchemeSettings(const Dictionary& dict) {
    dict.checkKeywords({"kernel", "hOverDx", "density", "densityDiffusion", "viscosity", "walls",
                        "integrator", "timeStep", "sortInterval", "neighbourListSkin", "shifting",
                        "leavingParticles", "pressureGradient"});
    SchemeSettings s;
    s.kernel = dict.getChoiceOrDefault("kernel", kernelNames(), s.kernel);
    s.hOverDx = dict.getOrDefault("hOverDx", s.hOverDx);
    if (!(s.hOverDx >= 0.5 && s.hOverDx <= 4.0))
        dict.fail("hOverDx", "hOverDx must lie between 0.5 and 4 (1.2 to 1.5 is usual)");
    s.density = dict.getChoiceOrDefault("density", {"continuity", "summation"}, s.density);

    if (dict.found("densityDiffusion")) {
        const Dictionary& diffusion = dict.subDict("densityDiffusion");
        diffusion.checkKeywords({"model", "delta"});
        s.densityDiffusion = diffusion.getChoice("model", densityDiffusionNames());
        s.densityDiffusionDelta = diffusion.getOrDefault("delta", s.densityDiffusionDelta);
        if (!(s.densityDiffusionDelta >= 0 && s.densityDiffusionDelta <= 1))
            diffusion.fail("delta", "delta must lie between 0 and 1 (0.1 is usual)");
    }
    if (dict.found("viscosity")) {
        const Dictionary& viscosity = dict.subDict("viscosity");
        viscosity.checkKeywords({"model", "alpha", "form"});
        s.viscosity = viscosity.getChoice("model", {"none", "artificial", "laminar"});
        if (s.viscosity != "laminar" && viscosity.found("form"))
            viscosity.fail("form", "form chooses the pair form of the laminar model, not of " + s.viscosity);
        s.laminarForm = viscosity.getChoiceOrDefault("form", {"morris", "unregularised"}, s.laminarForm);
        if (s.viscosity != "artificial" && viscosity.found("alpha"))
            viscosity.fail("alpha", "alpha is the coefficient of the artificial model; the " + s.viscosity +
                                        " model has none (laminar takes nu from constant/transportProperties)");
        s.artificialAlpha = viscosity.getOrDefault("alpha", s.artificialAlpha);
        if (!(s.artificialAlpha >= 0)) viscosity.fail("alpha", "alpha must not be negative");
    }
    if (dict.found("walls")) {
        const Dictionary& walls = dict.subDict("walls");
        walls.checkKeywords({"model"});
        s.walls = walls.getChoice("model", {"generalizedWall", "dynamic"});
    }
    s.integrator = dict.getChoiceOrDefault("integrator", {"symplectic", "euler", "rk2", "predictorCorrector"},
                                            s.integrator);
    if (dict.found("timeStep")) {
        const Dictionary& timeStep = dict.subDict("timeStep");
        timeStep.checkKeywords({"courant", "force", "viscous", "capillary"});
        s.courant = timeStep.getOrDefault("courant", s.courant);
        s.force = timeStep.getOrDefault("force", s.force);
        s.viscous = timeStep.getOrDefault("viscous", s.viscous);
        s.capillary = timeStep.getOrDefault("capillary", s.capillary);
        for (const char* key : {"courant", "force", "viscous", "capillary"}) {
            const double value = timeStep.getOrDefault(key, 0.1);
            if (!(value > 0 && value <= 1)) timeStep.fail(key, std::string(key) + " must lie in (0, 1]");
        }
    }
    // Dynamic walls are defined by their continuity density; a summation over a wall
    // particle's fluid neighbours would leave it far below rho0 (its support is half empty).
    if (s.density == "summation" && s.walls == "dynamic")
        dict.fail("density", "density summation needs walls { model generalizedWall; }: dynamic walls "
                             "take their density from the continuity equation");
    // The diffusion term is a correction of the continuity equation's density; summation
    // recomputes the density from the positions and has nothing to diffuse.
    if (s.density == "summation" && s.densityDiffusion != "none")
        dict.fail("density", "density summation takes no densityDiffusion (it applies to density "
                             "continuity); set densityDiffusion { model none; } or density continuity");
    if (dict.found("shifting")) {
        const Dictionary& shifting = dict.subDict("shifting");
        shifting.checkKeywords({"model", "mach", "freeSurface"});
        s.shifting = shifting.getChoice("model", {"none", "sun"});
        if (s.shifting == "sun") {
            s.shiftingMach = shifting.get<double>("mach");
            if (!(s.shiftingMach > 0 && s.shiftingMach < 1))
                shifting.fail("mach", "mach, the flow's reference Mach number U / c0, must lie in (0, 1)");
            // yes: only tangential shifts at and near a free surface (ParticleShifting.hpp).
            s.shiftingFreeSurface = shifting.getOrDefault<bool>("freeSurface", s.shiftingFreeSurface);
            // The shift is added in the drift of these two schemes (Solver.cpp).
            if (s.integrator != "symplectic" && s.integrator != "euler")
                dict.fail("shifting", "shifting { model sun; } needs integrator symplectic or euler");
        }
    }
    if (dict.found("pressureGradient")) {
        const Dictionary& pressureGradient = dict.subDict("pressureGradient");
        pressureGradient.checkKeywords({"correction"});
        s.pressureGradientCorrection =
            pressureGradient.getChoice("correction", {"none", "kernelGradient"});
    }
    s.leavingParticles = dict.getChoiceOrDefault("leavingParticles", {"remove", "stop"}, s.leavingParticles);
    if (const Entry* entry = dict.findEntry("leavingParticles")) s.leavingParticlesWhere = entry->where();
    s.sortInterval = dict.getOrDefault("sortInterval", s.sortInterval);
    if (s.sortInterval < 1) dict.fail("sortInterval", "sortInterval must be at least 1");
    s.neighbourListSkin = dict.getOrDefault("neighbourListSkin", s.neighbourListSkin);
    if (!(s.neighbourListSkin >= 0 && s.neighbourListSkin <= 0.5))
        dict.fail("neighbourListSkin",
                  "neighbourListSkin (a fraction of the kernel support) must lie between 0 (a search every step) and "
                  "0.5; 0.05 is the default");
    return s;
}

TransportSettings readTransportSettings(const Dictionary& dict) {
    dict.checkKeywords({"rho0", "nu", "equationOfState"});
    TransportSettings t;
    t.rho0 = dict.get<double>("rho0");
    if (!(t.rho0 > 0)) dict.fail("rho0", "rho0 must be positive");
    t.nu = dict.getOrDefault("nu", t.nu);
    if (!(t.nu >= 0)) dict.fail("nu", "nu must not be negative");
    if (dict.found("equationOfState")) {
        const Dictionary& eos = dict.subDict("equationOfState");
        eos.checkKeywords({"model", "c0", "gamma", "expectedSpeed"});
        t.equationOfState = eos.getChoiceOrDefault("model", equationOfStateNames(), t.equationOfState);
        const Entry* c0 = eos.findEntry("c0");
        if (c0 && !(c0->tokens().size() == 1 && c0->tokens()[0].text == "auto")) {
            t.autoSoundSpeed = false;
            t.c0 = eos.get<double>("c0");
            if (!(t.c0 > 0)) eos.fail("c0", "c0 must be positive, or auto");
        }
        if (eos.found("gamma") && t.equationOfState != "tait")
            eos.fail("gamma", "gamma is the exponent of the tait model; the " + t.equationOfState +
                                  " model has none (remove gamma, or use model tait)");
        t.gamma = eos.getOrDefault("gamma", t.gamma);
        if (!(t.gamma >= 1)) eos.fail("gamma", "gamma must be at least 1 (7 for water)");
        t.expectedSpeed = eos.getOrDefault("expectedSpeed", t.expectedSpeed);
        if (!(t.expectedSpeed >= 0)) eos.fail("expectedSpeed", "expectedSpeed must not be negative");
    }
    return t;
}

EquationOfState equationOfStateFor(const TransportSettings& transport, double c0) {
    return EquationOfState(equationOfStateModel(transport.equationOfState), transport.rho0, c0, transport.gamma);
}

Eigen::Vector3d readGravity(const Dictionary& dict) {
    dict.checkKeywords({"dimensions", "value"});
    return dict.get<Eigen::Vector3d>("value");
}

Eigen::Vector3d readBodyForce(const Dictionary& dict) {
    dict.checkKeywords({"dimensions", "value"});
    const Eigen::Vector3d value = dict.get<Eigen::Vector3d>("value");
    if (!value.allFinite()) dict.fail("value", "the body force must be finite");
    return value;
}

CaseSettings readCaseSettings(const std::filesystem::path& caseDir) {
    CaseSettings settings;
    settings.scheme = readSchemeSettings(Dictionary::readFile(caseDir / "system" / "sphSchemes"));
    settings.transport =
        readTransportSettings(Dictionary::readFile(caseDir / "constant" / "transportProperties"));
    if (std::filesystem::exists(caseDir / "constant" / "g"))
        settings.gravity = readGravity(Dictionary::readFile(caseDir / "constant" / "g"));
    if (std::filesystem::exists(caseDir / "constant" / "bodyForce"))
        settings.bodyForce = readBodyForce(Dictionary::readFile(caseDir / "constant" / "bodyForce"));
    if (settings.scheme.viscosity == "laminar" && !(settings.transport.nu > 0)) {
        const Dictionary transport = Dictionary::readFile(caseDir / "constant" / "transportProperties");
        transport.fail(transport.found("nu") ? "nu" : "rho0",
                       "viscosity { model laminar; } in system/sphSchemes needs nu > 0 (m^2/s) here");
    }
    return settings;
}

}  // namespace meniscus
