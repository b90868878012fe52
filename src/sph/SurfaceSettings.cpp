#include "sph/SurfaceSettings.hpp"

namespace meniscus {

const std::vector<std::string>& surfaceTensionModelNames() {
    static const std::vector<std::string> names{"none", "akinci", "pairwise", "csf", "surfaceStress", "surfaceEnergy"};
    return names;
}

std::string toString(SurfaceTensionModel model) {
    return surfaceTensionModelNames()[static_cast<std::size_t>(model)];
}

namespace {

SurfaceTensionModel surfaceTensionModelNamed(const std::string& name) {
    const auto& names = surfaceTensionModelNames();
    for (std::size_t k = 0; k < names.size(); ++k)
        if (names[k] == name) return static_cast<SurfaceTensionModel>(k);
    return SurfaceTensionModel::none;  // getChoice has checked the name
}

}  // namespace

SurfaceTensionSettings readSurfaceTensionSettings(const Dictionary& surfaceProperties) {
    // wetting (Akinci adhesion per wall group) is read against the domain's groups by
    // sph/AdhesionSettings.hpp.
    surfaceProperties.checkKeywords({"surfaceTension", "wetting"});
    SurfaceTensionSettings settings;
    settings.file = surfaceProperties.name();
    if (!surfaceProperties.found("surfaceTension")) return settings;
    const Dictionary& dict = surfaceProperties.subDict("surfaceTension");
    dict.checkKeywords({"model", "sigma", "gamma", "correction", "curvature", "extendCurvature"});
    settings.model = surfaceTensionModelNamed(dict.getChoice("model", surfaceTensionModelNames()));
    if (dict.found("sigma")) settings.sigma = dict.get<double>("sigma");
    if (dict.found("gamma")) settings.gamma = dict.get<double>("gamma");
    if (dict.found("correction"))
        settings.correctedColourGradient = dict.getChoice("correction", {"none", "kernelGradient"}) == "kernelGradient";
    if (dict.found("curvature"))
        settings.interfaceCurvature = dict.getChoice("curvature", {"particle", "interface"}) == "interface";
    if (dict.found("extendCurvature")) settings.extendCurvature = dict.get<bool>("extendCurvature");
    if (settings.model == SurfaceTensionModel::none) return settings;

    const std::string model = toString(settings.model);
    if (settings.correctedColourGradient && settings.model != SurfaceTensionModel::csf)
        dict.fail("correction", "the kernel-gradient correction of the colour gradient is csf's only (model " + model +
                                    " has none): remove it or set model csf");
    for (const char* keyword : {"curvature", "extendCurvature"})
        if (dict.found(keyword) && settings.model != SurfaceTensionModel::csf)
            dict.fail(keyword, std::string(keyword) + " is csf's curvature option only (model " + model +
                                   " has no curvature estimate): remove it or set model csf");
    if (settings.sigma && settings.gamma)
        dict.fail("gamma", "give either sigma (N/m) or the raw coefficient gamma, not both");
    if (settings.sigma && !(*settings.sigma > 0)) dict.fail("sigma", "sigma must be positive (N/m)");
    if (settings.gamma && !(*settings.gamma > 0)) dict.fail("gamma", "gamma must be positive");
    switch (settings.model) {
        case SurfaceTensionModel::akinci:
            if (!settings.sigma && !settings.gamma)
                dict.fail("model", "model akinci needs sigma (N/m) or its raw coefficient gamma");
            break;
        case SurfaceTensionModel::pairwise:
            // The seed's cohesion has no calibrated relation to sigma (DESIGN.md: comparison only).
            if (!settings.gamma)
                dict.fail(settings.sigma ? "sigma" : "model",
                          "model pairwise takes its raw coefficient gamma (the seed's alpha), not sigma; "
                          "for sigma in N/m use model akinci, csf, surfaceStress or surfaceEnergy");
            break;
        case SurfaceTensionModel::csf:
        case SurfaceTensionModel::surfaceStress:
        case SurfaceTensionModel::surfaceEnergy:
            if (!settings.sigma)
                dict.fail(settings.gamma ? "gamma" : "model",
                          "model " + model + " takes sigma in N/m (it has no raw coefficient)");
            break;
        case SurfaceTensionModel::none: break;
    }
    return settings;
}

SurfaceTensionSettings readSurfaceProperties(const std::filesystem::path& caseDir) {
    const std::filesystem::path file = caseDir / "constant" / "surfaceProperties";
    if (!std::filesystem::exists(file)) return {};
    return readSurfaceTensionSettings(Dictionary::readFile(file));
}

}  // namespace meniscus
