#pragma once
// contactAngle: the angle a drop resting on a wall makes with it, measured inside the
// liquid, from the free-surface particles of the drop (FreeSurface.hpp) by two estimates:
//
//  - thetaFit: a least-squares circle (sphere in 3D) through the surface particles more
//    than excludeLayers spacings above the wall (Kasa 1976, IEEE Trans. Instrum. Meas.
//    25:8: the algebraic fit |x|^2 = 2 c.x + k, linear in c and k). The particles sit half a
//    spacing inside the surface, so the surface's radius is R = R_fit + dx/2, and
//    cos(theta) = (w - c.n) / R, w the wall's surface along its normal n.
//  - thetaCap: theta = 2 atan(h / a) of a spherical cap of height h above the wall and base
//    radius a (the half width of the drop's bottom layer plus dx/2), no fit, exact for a cap.
//
// The surface particles are found with the case's kernel at h = 1.3 dx, the h at which the
// thresholds of FreeSurface.hpp flag the outer layer only (surfaceThresholdsHOverDx): at
// the case's h = 2.0 dx they flag part of the second layer as well, and the fit read the
// lattice caps of a 150-degree drop 3.1, 2.2, 1.4, 1.0 degrees high at R0/dx 10, 15, 20, 30
// (doc/validation.md, "Sessile drops: the receding angles' drift (session 12)").
//
// The wall's surface w is the largest x.n + dx/2 of the wall group's particles under the
// drop's footprint (within its extent across n), so a tank's side walls do not count.
//
//   angle
//   {
//       type           contactAngle;
//       walls          (plate);        // the wall groups the drop rests on; default all walls
//       groups         (drop);         // default all fluid
//       normal         (0 1 0);        // out of the wall; default (0 1 0) in 2D, (0 0 1) in 3D
//       excludeLayers  2;              // surface particles this close to the wall left out of the fit
//       surfaceThreshold 0.9;
//       surface        kernelSum;      // kernelSum (threshold surfaceThreshold) | colourGradient
//                                      // (h |grad c| > gradientThreshold, default 0.4: for
//                                      // akinci drops, whose packed surface the sum misses)
//   }
//
// Writes postProcessing/<name>/<startTime>/<name>.dat (angles in degrees):
// time thetaFit thetaCap radius baseRadius height; nan for what cannot be measured (no wall
// under the drop, no particle next to the wall for the cap, too few surface points to fit).

#include "post/DatFile.hpp"
#include "post/FreeSurface.hpp"
#include "post/FunctionObject.hpp"
#include "post/KernelFunction.hpp"
#include "post/ParticleSelection.hpp"

#include <optional>

namespace meniscus {

class ContactAngle : public FunctionObject {
public:
    ContactAngle(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context);
    void execute(const Snapshot& snapshot) override;

    struct Settings {
        Eigen::Vector3d normal = Eigen::Vector3d(0, 1, 0);
        double excludeLayers = 2;
        double surfaceThreshold = defaultSurfaceThreshold;
        bool colourGradient = false;  // surface particles by the colour gradient (FreeSurface.hpp)
        double gradientThreshold = defaultSurfaceGradientThreshold;
    };
    struct Result {
        double thetaFit = 0, thetaCap = 0;  // degrees
        double radius = 0, baseRadius = 0, height = 0;
        double wallSurface = 0;
        std::size_t fitCount = 0;
    };
    static Result measure(const Snapshot& snapshot, const std::vector<std::size_t>& drop,
                          const std::vector<std::size_t>& wall, const KernelFunction& kernel,
                          const Settings& settings);

private:
    GroupSelection drop_;
    GroupSelection wall_;
    KernelFunction kernel_;
    Settings settings_;
    std::optional<DatFile> output_;
};

}  // namespace meniscus
