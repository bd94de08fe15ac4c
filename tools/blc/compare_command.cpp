// blc compare: error metrics between two images, and an optional heat map of the error.
#include "commands.hpp"

#include "blc/image.hpp"

#include <cstdio>

namespace blc::cli {

Status runCompare(const Invocation& inv, const DiagnosticConsumer& diagnostics) {
    const std::optional<Image> a = readImage(inv.inputs[0], diagnostics);
    const std::optional<Image> b = readImage(inv.inputs[1], diagnostics);
    if (!a || !b) return Status::UsageOrIo;
    const std::optional<ImageDifference> d = compareImages(*a, *b, diagnostics);
    if (!d) return Status::UsageOrIo;
    if (!inv.heatmap.empty() &&
        !writeImage(inv.heatmap, errorHeatmap(*a, *b, inv.heatmapScale), diagnostics))
        return Status::UsageOrIo;
    std::printf("rms %.6f\nrms_8bit %.6f\npsnr %.2f dB\nmax_abs %.6f\n", d->rms, d->rms8Bit,
                d->psnr, d->maxAbs);
    return Status::Ok;
}

}  // namespace blc::cli
