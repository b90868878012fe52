#pragma once
// The smoothing kernel of a case (system/sphSchemes `kernel`, h = hOverDx * spacing from
// constant/domain) chosen at run time, for the function objects that interpolate or sum
// over neighbours. The solver instantiates its loop per kernel type (sph/Kernels.hpp); a
// function object runs at output times only, so one indirect call per pair is cheap here.

#include "post/FunctionObject.hpp"

#include <functional>
#include <optional>
#include <string>

namespace meniscus {

class KernelFunction {
public:
    KernelFunction(const std::string& name, int dimensions, double h);

    double value(double r) const { return value_(r); }
    double derivative(double r) const { return derivative_(r); }  // dW/dr
    double support() const { return support_; }
    double h() const { return h_; }
    int dimensions() const { return dimensions_; }

private:
    std::function<double(double)> value_;
    std::function<double(double)> derivative_;
    double support_ = 0;
    double h_ = 0;
    int dimensions_ = 2;
};

// The kernel that system/sphSchemes of the case names, h from its hOverDx and the domain's
// spacing (the solver's defaults where sphSchemes leaves them out); with `hOverDx` given,
// the same kernel at h = hOverDx * spacing instead (for thresholds calibrated at that h).
KernelFunction caseKernel(const FunctionObjectContext& context, std::optional<double> hOverDx = std::nullopt);

}  // namespace meniscus
