#pragma once
// constant/surfaceProperties (DESIGN.md): the surface-tension model and its coefficient,
//   surfaceTension { model akinci; sigma 0.0728; }
//   surfaceTension { model csf; sigma 0.0728; correction kernelGradient; }  // none | kernelGradient
//   surfaceTension { model csf; sigma 0.0728; curvature interface; extendCurvature yes; }  // particle | interface
//   // none | akinci | pairwise | csf | surfaceStress | surfaceEnergy
// sigma in N/m (akinci, csf, surfaceStress, surfaceEnergy), or the model's raw coefficient `gamma` (akinci's gamma,
// pairwise's alpha). A case without the file has no surface tension. The conversion of
// sigma to akinci's gamma is sph/SurfaceCalibration.hpp; the models sph/SurfaceTension.hpp. The `wetting` entry
// (adhesion per wall group) is sph/AdhesionSettings.hpp.

#include "core/Dictionary.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace meniscus {

enum class SurfaceTensionModel { none, akinci, pairwise, csf, surfaceStress, surfaceEnergy };

const std::vector<std::string>& surfaceTensionModelNames();
std::string toString(SurfaceTensionModel model);

struct SurfaceTensionSettings {
    SurfaceTensionModel model = SurfaceTensionModel::none;
    std::optional<double> sigma;  // N/m
    std::optional<double> gamma;  // the model's own coefficient (akinci gamma, pairwise alpha)
    // csf only: `correction kernelGradient;` computes grad c with the kernel-gradient
    // correction (sph/SurfaceTension.hpp, ContinuumSurfaceForce); none by default.
    bool correctedColourGradient = false;
    // csf only (sph/SurfaceTension.hpp, ContinuumSurfaceForce): `curvature interface;` moves
    // each curvature from the particle's level surface out to the interface (default
    // `particle`); `extendCurvature yes;` gives the particles below the normal threshold
    // their neighbours' curvature and the force of their colour gradient (default no).
    bool interfaceCurvature = false;
    bool extendCurvature = false;
    std::string file;             // where they came from, for the log
};

// The surfaceTension sub-dictionary of a parsed constant/surfaceProperties.
SurfaceTensionSettings readSurfaceTensionSettings(const Dictionary& surfaceProperties);

// constant/surfaceProperties of the case; model none when the file does not exist.
SurfaceTensionSettings readSurfaceProperties(const std::filesystem::path& caseDir);

}  // namespace meniscus
