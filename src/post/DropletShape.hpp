#pragma once
// dropletShape: the shape and motion of one drop (the chosen fluid groups, all fluid by
// default): its centroid sum V_i x_i / V, its volume V = sum V_i (V_i = m_i / rho_i; an area
// per unit depth in 2D), the equivalent radius (V / pi)^(1/2) in 2D or (3V / 4 pi)^(1/3) in
// 3D, the semi-axes of the ellipse (ellipsoid) with the same second moments, the
// asphericity, and the mass-weighted mean velocity.
//
// Semi-axes: the second-moment tensor C = sum V_i [(x_i - c)(x_i - c)^T + s_i^2/12 I] / V,
// each particle counted as its own cell of side s_i = V_i^(1/Dim) (a cube's moment about
// its centre is s^2/12 per axis), has eigenvalues a^2/4 for a uniform ellipse of semi-axis a
// and a^2/5 for an ellipsoid: a_k = 2 sqrt(lambda_k) in 2D, sqrt(5 lambda_k) in 3D, largest
// first.
// Asphericity: std/mean of |x_i - c| over the free-surface particles (FreeSurface.hpp):
// 0 for a circle up to the lattice's roughness. Its surface is the particles whose kernel sum
// with the case's own h is below surfaceThreshold, several layers when h is wide (568 of the
// 1,000 particles of a drop of R/dx 6.2 at h = 2 dx), so it reads 7-9% for a sphere cut
// from a lattice at h = 2 dx: the layer's thickness, not the shape.
// Colour-level radius and asphericity: the mean and std/mean of the radius at which the
// drop's colour field crosses 1/2 along fixed rays from the centroid (ColourLevelSurface.hpp;
// h_m = 1.3 dx whatever the case's h): 1.8% for that lattice sphere (centred off its symmetry
// points), 0.9% at R/dx 12.4 (testColourLevelSurface).
//
//   drop
//   {
//       type              dropletShape;
//       groups            (drop);        // default all fluid
//       surfaceThreshold  0.9;           // kernel sum below which a particle is on the surface
//       writeControl      timeStep;  writeInterval 10;
//   }
//
// Writes postProcessing/<name>/<startTime>/<name>.dat:
// time x y [z] volume radius a b [c] asphericity U_x U_y [U_z] colourLevelRadius
// colourLevelAsphericity (the last two appended in session 11, so older readers of the
// columns by position still read the same ones).

#include "post/DatFile.hpp"
#include "post/FunctionObject.hpp"
#include "post/KernelFunction.hpp"
#include "post/ParticleSelection.hpp"

#include <optional>

namespace meniscus {

struct DropletMeasures {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    double volume = 0;
    double radius = 0;
    Eigen::Vector3d semiAxes = Eigen::Vector3d::Zero();  // largest first; 2 in 2D
    double asphericity = 0;             // over the kernel-sum surface particles
    double colourLevelRadius = 0;       // the mean radius of the colour field's 1/2 level
    double colourLevelAsphericity = 0;  // its std/mean over the rays
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
    std::size_t count = 0;
    std::size_t surfaceCount = 0;
};

// Centroid, volume, equivalent radius, semi-axes and velocity (no neighbour search).
DropletMeasures measureDropletBulk(const Snapshot& snapshot, const std::vector<std::size_t>& particles);

class DropletShape : public FunctionObject {
public:
    DropletShape(const std::string& name, const Dictionary& dict, const FunctionObjectContext& context);
    void execute(const Snapshot& snapshot) override;

    static DropletMeasures measure(const Snapshot& snapshot, const std::vector<std::size_t>& particles,
                                   const KernelFunction& kernel, double surfaceThreshold);

private:
    GroupSelection drop_;
    KernelFunction kernel_;
    double surfaceThreshold_;
    std::optional<DatFile> output_;
};

}  // namespace meniscus
