#include "post/KernelFunction.hpp"

#include "sph/Kernels.hpp"
#include "sph/SphSettings.hpp"

namespace meniscus {

namespace {

template <int Dim>
void bindKernel(const std::string& name, double h, std::function<double(double)>& value,
                std::function<double(double)>& derivative, double& support) {
    visitKernel<Dim>(name, [&]<class Kernel>(std::type_identity<Kernel>) {
        const Kernel kernel(h);
        value = [kernel](double r) { return kernel.value(r); };
        derivative = [kernel](double r) { return kernel.derivative(r); };
        support = kernel.support();
    });
}

}  // namespace

KernelFunction::KernelFunction(const std::string& name, int dimensions, double h)
    : h_(h), dimensions_(dimensions) {
    if (!(h > 0)) throw FatalError("the smoothing length h must be positive");
    if (dimensions == 2) bindKernel<2>(name, h, value_, derivative_, support_);
    else if (dimensions == 3) bindKernel<3>(name, h, value_, derivative_, support_);
    else throw FatalError("dimensions must be 2 or 3, not " + std::to_string(dimensions));
}

KernelFunction caseKernel(const FunctionObjectContext& context, std::optional<double> hOverDx) {
    const SchemeSettings scheme =
        readSchemeSettings(Dictionary::readFile(context.caseDir / "system" / "sphSchemes"));
    return KernelFunction(scheme.kernel, context.domain.dimensions,
                          hOverDx.value_or(scheme.hOverDx) * context.domain.spacing);
}

}  // namespace meniscus
