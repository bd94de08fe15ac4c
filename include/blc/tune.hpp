// blc tune: a per-line search for the cheapest variant of a scene that keeps its accuracy. Each
// source line with varying instructions takes one of a few rule sets (the cheapest, "mean",
// drops the line's variance); the search measures the error of every variant it tries against
// ground truth on the scene's image and its cost by a model of the kernel's instructions
// calibrated on lavapipe timings, and confirms the front's members by measured frame times
// (docs/tune.md).
#pragma once

#include "blc/compiler.hpp"
#include "blc/evaluate.hpp"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace blc {

struct TuneOptions {
    unsigned width = 480;  // the image the error is measured on, as blc render's
    unsigned height = 320;
    float sigma = 0.5F;
    unsigned truthSamples = 1000;  // of ground truth, per pixel
    std::uint64_t seed = 1;        // of ground truth's samples
    std::string cacheDir;          // ground truth is kept here when set (as bench's)
    double budget = 3.0;           // the chosen variant's time at most this times the original's
    double targetError = 0.0;      // when above 0: the cheapest variant within this error instead
    double seconds = 60.0;         // the search stops trying variants after this long
    // The rule sets a line may take, the first also the variant's default for lines it does
    // not name; empty: blc, blc:independent, li20:box, blc:linear, yb18, mean.
    std::vector<RuleSet> choices;
    // Where set, the search starts from this variant (a variant tuned before, say): it is
    // measured first and the local search runs from it before the search from scratch. Each of
    // its lines' rules must be among the choices.
    std::optional<Variant> start;
    // Told what the search does, one short line at a time.
    std::function<void(const std::string&)> progress;
};

// One variant the search measured.
struct TunedVariant {
    Variant variant;
    double cost = 0.0;       // the model's instructions per pixel
    double modelTime = 0.0;  // the model's frame time over the original's
    double time = 0.0;       // the measured frame time over the original's (0: not measured)
    double error = 0.0;      // rms_8bit against ground truth, as bench's
};

struct TuneResult {
    Status status = Status::Internal;
    std::vector<TunedVariant> front;  // the Pareto front of what was tried, by time
    std::size_t chosen = 0;           // in `front`
    double originalError = 0.0;
    double truthError = 0.0;  // ground truth's mean standard error: differences below it are noise
    std::size_t lines = 0;    // source lines with varying instructions
    std::size_t tried = 0;    // variants compiled and evaluated
    std::size_t failed = 0;   // of them, those blc failed to compile (an internal error)
    std::size_t nonFinite = 0;  // of them, those with a NaN in the image: kept out of the front
    double seconds = 0.0;       // the whole search, ground truth included
    double calibration = 0.0;   // R² of the cost model's fit to the measured times
};

TuneResult tune(const std::string& shader, const CompileOptions& options,
                const TuneOptions& tuneOptions, Evaluator& evaluator,
                const DiagnosticConsumer& diagnostics);

}  // namespace blc
