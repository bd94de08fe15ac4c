// The per-line search of blc tune (docs/tune.md): every line starts at the most accurate choice;
// the change of error and cost when one line alone takes each other choice is measured; the
// lines' choices are combined by a sweep over the price of error in cost (each line taking the
// choice that minimises its error plus the price times its cost); under a budget a descent
// walks down to it; a local search from the best changes one line at a time while that helps;
// the cost model is fitted again on the timed front and the last two steps repeated. Every
// variant is compiled and its error measured on the whole image; compiled kernels that come out
// the same are measured once.
#include "blc/tune.hpp"

#include "blc/bench.hpp"
#include "frontend/composer.hpp"
#include "tune/kernel_cost.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <utility>

namespace blc {
namespace {

using Clock = std::chrono::steady_clock;
using Assignment = std::vector<std::size_t>;  // per line, an index into the choices

// Rounds of a variant's timing side by side with the original (Evaluator::timeSideBySide).
constexpr unsigned kTimedRounds = 7;
// Each round also runs the shader at this many samples, as the bench's rounds pass through
// supersampling: the original timed beside the variant alone keeps its buffers in the cache and
// runs faster than in the bench, by 10-20% of the ratio (docs/tune.md, "The objectives").
constexpr unsigned kSamplesInTheRound = 16;

struct Line {
    std::string file;
    unsigned line = 0;
    bool operator<(const Line& o) const { return std::tie(file, line) < std::tie(o.file, o.line); }
};

// What a variant is chosen for: the lowest error within a time budget, or (a target error
// above 0) the lowest cost within that error.
struct Goal {
    double budget = 0.0;
    double targetError = 0.0;
};

struct Trial {
    // false: a choice has no rule for an instruction of its line, blc failed to compile it, or
    // the image has a NaN
    bool compiled = false;
    double cost = 0.0;
    double error = 0.0;
    double time = 0.0;  // measured, over the original's; 0: not measured
};

class Search {
public:
    Search(const std::string& shader, const CompileOptions& options, const TuneOptions& tune,
           Evaluator& evaluator, const DiagnosticConsumer& diagnostics)
        : shader_(shader),
          options_(options),
          tune_(tune),
          evaluator_(evaluator),
          diagnostics_(diagnostics),
          start_(Clock::now()),
          deadline_(start_ + std::chrono::duration_cast<Clock::duration>(
                                 std::chrono::duration<double>(tune.seconds))),
          goal_{tune.budget, tune.targetError} {
        choices_ = tune.choices;
        if (choices_.empty())
            for (const char* name :
                 {"blc", "blc:independent", "li20:box", "blc:linear", "yb18", "mean"})
                choices_.push_back(*ruleSetFromName(name));
    }

    TuneResult run() {
        TuneResult result;
        result.status = prepare(&result);
        if (result.status != Status::Ok) return result;
        std::optional<Assignment> start;
        if (tune_.start) {
            start = assignmentOf(*tune_.start);
            if (!start) {
                result.status = Status::UsageOrIo;
                return result;
            }
        }
        // Every line at one choice: the fixed sets, measured for the cost model's calibration
        // (past the time allowed, the first and the last alone: a program whose variants compile
        // slowly still has the most accurate and the cheapest, the original under "mean").
        for (std::size_t c = 0; c < choices_.size(); ++c) {
            if (c != 0 && c + 1 != choices_.size() && !timeLeft()) continue;
            say("every line " + ruleSetName(choices_[c]));
            if (!measure(Assignment(lines_.size(), c), true)) return failed(result);
        }
        calibrate(&result);
        if (start) {
            say("the start");
            if (!measure(*start, false)) return failed(result);
            localSearch(*start, goal_, true);
        }
        attribute();
        combine();
        descend();
        localSearch(best(goal_), goal_);
        // The model again with the front's members timed (mixtures of choices, which the fixed
        // sets do not sample), and the search again on it: a budget is only as good as the model.
        if (goal_.targetError == 0.0 && timeLeft()) {
            if (!timeAll(front())) return failed(result);
            calibrate(&result);
            descend();
            tighten();
            localSearch(best(goal_), goal_);
        }
        result.status = confirm(&result);
        result.tried = trials_.size();
        result.seconds = std::chrono::duration<double>(Clock::now() - start_).count();
        return result;
    }

private:
    TuneResult& failed(TuneResult& result) {
        result.status = status_;
        return result;
    }

    void say(const std::string& what) const {
        if (tune_.progress) tune_.progress(what);
    }
    bool timeLeft() const { return Clock::now() < deadline_; }

    // Ground truth, the original's error and time, and the lines the choices apply to.
    Status prepare(TuneResult* result) {
        inputs_ = pixelInputs(tune_.width, tune_.height, tune_.sigma);
        CompileOptions o = options_;
        o.kernel = Kernel::BandlimitedMean;
        o.rules = choices_.front();
        o.ruleAt.clear();
        // The front end and normalization once; each variant is then band-limited only.
        Status normalized = Status::Ok;
        normalized_ = normalizeFile(shader_, o, diagnostics_, &normalized);
        if (!normalized_) return normalized;
        const CompileResult first = compileNormalized(*normalized_, o, diagnostics_);
        if (first.status != Status::Ok) return first.status;
        if (!requirePixelPosition(first.entry, shader_, "tune", diagnostics_))
            return Status::GlslError;
        std::set<Line> seen;
        // The kernel's own wrapper around the entry is no line of the user's.
        for (const RuleChoice& c : first.rules)
            if (c.line != 0 && c.file != frontend::kWrapperName &&
                seen.insert({c.file, c.line}).second)
                lines_.push_back({c.file, c.line});
        result->lines = lines_.size();

        say("ground truth");
        o.kernel = Kernel::SampleMeanAndError;
        const CompileResult truthKernel = compileFile(shader_, o, diagnostics_);
        if (truthKernel.status != Status::Ok) return truthKernel.status;
        EvalOptions truthOptions;
        truthOptions.samples = tune_.truthSamples;
        truthOptions.seed = tune_.seed;
        truthOptions.cacheDir = tune_.cacheDir;
        ImageGroundTruth truth = imageGroundTruth(evaluator_, truthKernel, inputs_, tune_.width,
                                                  tune_.height, truthOptions, diagnostics_);
        if (truth.status != Status::Ok) return truth.status;
        truth_ = std::move(truth.image);
        result->truthError = truth.standardError;
        // Differences of error below a quarter of ground truth's own are not told apart.
        tie_ = result->truthError / 4.0;

        say("the original");
        o.kernel = Kernel::Point;
        original_ = compileFile(shader_, o, diagnostics_);
        if (original_.status != Status::Ok) return original_.status;
        o.kernel = Kernel::SampleMean;
        supersampled_ = compileFile(shader_, o, diagnostics_);
        if (supersampled_.status != Status::Ok) return supersampled_.status;
        originalCost_ = search::kernelCost(original_.spirv);
        const Evaluation run = evaluator_.evaluate(original_, inputs_, {}, diagnostics_);
        if (run.status != Status::Ok) return run.status;
        const std::optional<double> error = errorOf(run, original_);
        if (!error) return Status::Internal;
        result->originalError = *error;
        return Status::Ok;
    }

    std::optional<double> errorOf(const Evaluation& run, const CompileResult& kernel) const {
        const Image image = resultImage(run.values, kernel, tune_.width, tune_.height);
        const std::optional<ImageDifference> d = compareImages(image, truth_, diagnostics_);
        if (!d) return std::nullopt;
        return d->rms8Bit;
    }

    // The assignment of a variant: per line the choice its rules are, its default where it names
    // none of the line; nothing after a diagnostic at a line whose rules are not a choice.
    std::optional<Assignment> assignmentOf(const Variant& variant) const {
        Assignment a(lines_.size(), 0);
        for (std::size_t l = 0; l < lines_.size(); ++l) {
            RuleSet rules = variant.rules;
            for (const RuleAt& at : variant.at)
                if (at.names(lines_[l].file, lines_[l].line)) rules = at.rules;
            const auto c = std::find(choices_.begin(), choices_.end(), rules);
            if (c == choices_.end()) {
                diagnostics_({Severity::Error, lines_[l].file, lines_[l].line, 0,
                              "--from: the variant takes " + ruleSetName(rules) +
                                  " here, which is not among the choices (--choices)"});
                return std::nullopt;
            }
            a[l] = static_cast<std::size_t>(c - choices_.begin());
        }
        return a;
    }

    // The variant file of an assignment: the first choice for the shader, the others by line.
    Variant variantOf(const Assignment& a) const {
        Variant v{choices_.front(), {}};
        for (std::size_t l = 0; l < lines_.size(); ++l)
            if (a[l] != 0) v.at.push_back({lines_[l].file, lines_[l].line, choices_[a[l]]});
        return v;
    }

    // Compiles and measures an assignment once; nullptr after an error that ends the search
    // (an assignment some choice cannot compile is kept as not compiled).
    const Trial* measure(const Assignment& a, bool timed) {
        auto known = trials_.find(a);
        if (known != trials_.end() &&
            (!timed || known->second.time > 0.0 || !known->second.compiled))
            return &known->second;
        CompileOptions o = options_;
        const Variant v = variantOf(a);
        o.rules = v.rules;
        o.ruleAt = v.at;
        std::vector<Diagnostic> messages;
        const CompileResult kernel =
            compileNormalized(*normalized_, o, [&](const Diagnostic& d) { messages.push_back(d); });
        Trial trial;
        if (kernel.status == Status::Unsupported) return &(trials_[a] = trial);
        // A bug in blc for one mixture of choices: reported once, and the search goes on
        // without that variant.
        if (kernel.status == Status::Internal && !messages.empty()) {
            if (failed_++ == 0)
                diagnostics_({Severity::Warning, messages.front().file, messages.front().line, 0,
                              messages.front().message + " (an internal error, in a variant the "
                                                         "search tried: it is left out)"});
            return &(trials_[a] = trial);
        }
        if (kernel.status != Status::Ok) {
            for (const Diagnostic& d : messages) diagnostics_(d);
            status_ = kernel.status;
            return nullptr;
        }
        trial.compiled = true;
        trial.cost = search::kernelCost(kernel.spirv);
        const auto same = bySpirv_.find(kernel.spirv);
        if (same != bySpirv_.end() && !timed) {
            trial.error = same->second;
            return &(trials_[a] = trial);
        }
        const Evaluation run = evaluator_.evaluate(kernel, inputs_, {}, diagnostics_);
        const std::optional<double> error =
            run.status == Status::Ok ? errorOf(run, kernel) : std::nullopt;
        if (!error) {
            status_ = run.status != Status::Ok ? run.status : Status::Internal;
            return nullptr;
        }
        // A variant whose image has a NaN (a rule off its domain under another line's choice)
        // is kept out of the front, and counted.
        trial.compiled = !std::isnan(*error);
        nonFinite_ += trial.compiled ? 0 : 1;
        trial.error = *error;
        if (timed) {
            // Beside the original, so that the machine's speed at the time cancels.
            const TimedKernel round[] = {
                {&original_, 0}, {&supersampled_, kSamplesInTheRound}, {&kernel, 0}};
            std::vector<double> seconds;
            status_ =
                evaluator_.timeSideBySide(round, inputs_, kTimedRounds, &seconds, diagnostics_);
            if (status_ != Status::Ok) return nullptr;
            trial.time = seconds[2] / seconds[0];
        }
        bySpirv_[kernel.spirv] = trial.error;
        return &(trials_[a] = trial);
    }

    // The cost model's time: a least-squares line in (log cost, log time) through the original
    // (its cost, 1) and every timed variant, so that the cheap variants, whose times are small,
    // weigh as much as the dear ones; R² says how well the instruction count predicts the time.
    void calibrate(TuneResult* result) {
        std::vector<std::pair<double, double>> points = {{std::log(originalCost_), 0.0}};
        for (const auto& [a, t] : trials_)
            if (t.compiled && t.time > 0.0) points.push_back({std::log(t.cost), std::log(t.time)});
        double mx = 0.0;
        double my = 0.0;
        for (const auto& [x, y] : points) {
            mx += x / static_cast<double>(points.size());
            my += y / static_cast<double>(points.size());
        }
        double sxx = 0.0;
        double sxy = 0.0;
        double syy = 0.0;
        for (const auto& [x, y] : points) {
            sxx += (x - mx) * (x - mx);
            sxy += (x - mx) * (y - my);
            syy += (y - my) * (y - my);
        }
        // Without a usable fit, time in proportion to the instructions.
        const bool fits = sxx > 0.0 && sxy > 0.0;
        exponent_ = fits ? sxy / sxx : 1.0;
        intercept_ = fits ? my - exponent_ * mx : -std::log(originalCost_);
        result->calibration = sxx > 0.0 && syy > 0.0 ? sxy * sxy / (sxx * syy) : 0.0;
    }
    double modelTime(const Trial& t) const {
        return std::exp(intercept_ + exponent_ * std::log(t.cost));
    }

    // The time a budget is held to: the model's while searching, the measured one for the
    // front's members once they are timed.
    double timeOf(const Trial& t) const {
        return measuredChoice_ && t.time > 0.0 ? t.time : modelTime(t);
    }

    // Whether trial a serves the goal better than b: within the budget (or the target error)
    // first, then the lower error (or cost), differences of error below the noise aside.
    bool better(const Trial& a, const Trial& b, const Goal& goal) const {
        if (!a.compiled || !b.compiled) return a.compiled && !b.compiled;
        const bool targeting = goal.targetError > 0.0;
        auto fits = [&](const Trial& t) {
            return targeting ? t.error <= goal.targetError : timeOf(t) <= goal.budget;
        };
        if (fits(a) != fits(b)) return fits(a);
        if (!fits(a)) return targeting ? a.error < b.error : timeOf(a) < timeOf(b);
        if (!targeting && std::abs(a.error - b.error) > tie_) return a.error < b.error;
        return a.cost < b.cost;
    }

    // Each line alone at each other choice; lines whose cheapest choice saves nothing are left
    // at the first. The lines that save most are measured first, while time is left.
    void attribute() {
        const Assignment base(lines_.size(), 0);
        const Trial baseTrial = *measure(base, false);
        const std::size_t cheapest = choices_.size() - 1;
        std::vector<std::pair<double, std::size_t>> savings;
        for (std::size_t l = 0; l < lines_.size() && timeLeft(); ++l) {
            say("line " + std::to_string(l + 1) + " of " + std::to_string(lines_.size()) + ": " +
                lines_[l].file + ":" + std::to_string(lines_[l].line));
            Assignment a = base;
            a[l] = cheapest;
            const Trial* t = measure(a, false);
            if (t == nullptr) return;
            record(l, cheapest, *t, baseTrial);
            if (t->compiled && baseTrial.cost - t->cost > 0.0)
                savings.push_back({baseTrial.cost - t->cost, l});
        }
        std::sort(savings.begin(), savings.end(), std::greater<>());
        for (const auto& [saved, l] : savings) {
            // A line that costs nothing in error at its cheapest needs nothing dearer.
            if (deltas_[l][cheapest].first <= tie_) continue;
            for (std::size_t c = 1; c < cheapest && timeLeft(); ++c) {
                Assignment a = base;
                a[l] = c;
                const Trial* t = measure(a, false);
                if (t == nullptr) return;
                record(l, c, *t, baseTrial);
            }
        }
    }
    void record(std::size_t line, std::size_t choice, const Trial& t, const Trial& base) {
        if (t.compiled) deltas_[line][choice] = {t.error - base.error, t.cost - base.cost};
    }

    // For each price of error in cost, every line takes the choice that minimises its change of
    // error plus the price times its change of cost, as if the lines' changes added up.
    void combine() {
        std::set<double> prices = {0.0};
        for (const auto& [l, byChoice] : deltas_)
            for (const auto& [c, d] : byChoice)
                if (d.second < 0.0 && d.first > 0.0) prices.insert(d.first / -d.second);
        std::vector<double> sweep(prices.begin(), prices.end());
        sweep.push_back(INFINITY);
        constexpr std::size_t kPrices = 16;
        const std::size_t step = std::max<std::size_t>(1, sweep.size() / kPrices);
        for (std::size_t i = 0; i < sweep.size() && timeLeft(); i += step) {
            say("combining the lines, price " + std::to_string(i + 1) + " of " +
                std::to_string(sweep.size()));
            Assignment a(lines_.size(), 0);
            for (const auto& [l, byChoice] : deltas_) {
                double best = 0.0;
                for (const auto& [c, d] : byChoice) {
                    const double value =
                        std::isinf(sweep[i]) ? d.second : d.first + sweep[i] * d.second;
                    if (value < best || (value == best && d.second < 0.0)) {
                        best = value;
                        a[l] = c;
                    }
                }
            }
            if (measure(a, false) == nullptr) return;
        }
    }

    Assignment best(const Goal& goal) const {
        auto it = trials_.begin();
        for (auto t = trials_.begin(); t != trials_.end(); ++t)
            if (better(t->second, it->second, goal)) it = t;
        return it->first;
    }

    // Under a budget that only the unfiltered variants meet, the combinations may jump from above
    // the budget to the original: from the cheapest variant more accurate than the best, one line
    // at a time to the choice that the attribution says costs least error per cost saved, each
    // step measured, until the variant fits the budget.
    void descend() {
        if (goal_.targetError > 0.0) return;
        const Trial& bestTrial = trials_.at(best(goal_));
        const Assignment* start = nullptr;
        for (const auto& [a, t] : trials_)
            if (t.compiled && t.error < bestTrial.error - tie_ &&
                (start == nullptr || t.cost < trials_.at(*start).cost))
                start = &a;
        if (start == nullptr) return;
        Assignment current = *start;
        while (modelTime(trials_.at(current)) > goal_.budget && timeLeft()) {
            say("descending to the budget, " + std::to_string(trials_.size()) + " variants tried");
            double bestRatio = INFINITY;
            std::optional<std::pair<std::size_t, std::size_t>> move;
            for (const auto& [l, byChoice] : deltas_) {
                const auto known = byChoice.find(current[l]);
                if (current[l] != 0 && known == byChoice.end()) continue;  // not attributed
                const std::pair<double, double> from =
                    current[l] == 0 ? std::pair{0.0, 0.0} : known->second;
                for (const auto& [c, d] : byChoice) {
                    const double saved = from.second - d.second;
                    if (saved <= 0.0) continue;
                    const double ratio = std::max(d.first - from.first, 0.0) / saved;
                    if (ratio < bestRatio) {
                        bestRatio = ratio;
                        move = {l, c};
                    }
                }
            }
            if (!move) return;
            current[move->first] = move->second;
            if (measure(current, false) == nullptr) return;
        }
    }

    // The budget's search can stay at the original when every single change from it is worse:
    // the cheapest variant on the front that is above the budget but more accurate than the best
    // within it is made cheaper by the target's search, within its error and a quarter more.
    void tighten() {
        const Trial& within = trials_.at(best(goal_));
        for (const Assignment& member : front()) {
            const Trial& t = trials_.at(member);
            if (modelTime(t) <= goal_.budget || t.error >= within.error - tie_) continue;
            localSearch(member, Goal{0.0, t.error * 1.25});
            return;
        }
    }

    // One line at a time to another choice, from `current`, while that serves the goal better.
    // From a start (`cheaperFirst`, before the attribution), the lines at the dearest choices
    // first (the choices go from the dearest to the cheapest), each to its cheaper choices
    // before its dearer ones, so that what saves most comes before the time runs out.
    void localSearch(Assignment current, const Goal& goal, bool cheaperFirst = false) {
        bool improved = true;
        while (improved && timeLeft()) {
            improved = requadrature(&current, goal);
            std::vector<std::size_t> lines(lines_.size());
            std::iota(lines.begin(), lines.end(), 0);
            if (cheaperFirst)
                std::stable_sort(lines.begin(), lines.end(), [&](std::size_t a, std::size_t b) {
                    return current[a] < current[b];
                });
            for (const std::size_t l : lines) {
                if (!timeLeft()) break;
                // A line the attribution measured no other choice of (out of time, or none
                // compiled).
                if (!deltas_.empty() && deltas_.count(l) == 0) continue;
                std::vector<std::size_t> others;
                for (std::size_t c = 0; c < choices_.size(); ++c)
                    if (c != current[l]) others.push_back(c);
                if (cheaperFirst)
                    std::stable_partition(others.begin(), others.end(),
                                          [&](std::size_t c) { return c > current[l]; });
                for (const std::size_t c : others) {
                    if (!timeLeft()) break;
                    say("local search, line " + std::to_string(l + 1));
                    Assignment a = current;
                    a[l] = c;
                    const Trial* t = measure(a, false);
                    if (t == nullptr) return;
                    if (better(*t, trials_.at(current), goal)) {
                        current = a;
                        improved = true;
                    }
                }
            }
        }
    }

    // Every line under one quadrature choice (gh:K) to another together, kept when that serves
    // the goal better. Lines under one gh:K integrate as one stretch of code; one of them alone
    // under another K splits it in two and costs more than both, so a move of one line at a
    // time does not reach the fewer nodes that may suffice.
    bool requadrature(Assignment* current, const Goal& goal) {
        bool improved = false;
        for (std::size_t from = 0; from < choices_.size(); ++from) {
            if (choices_[from].kind != RuleSet::Kind::Quadrature ||
                std::find(current->begin(), current->end(), from) == current->end())
                continue;
            for (std::size_t to = 0; to < choices_.size() && timeLeft(); ++to) {
                if (to == from || choices_[to].kind != RuleSet::Kind::Quadrature) continue;
                say("local search, " + ruleSetName(choices_[from]) + " to " +
                    ruleSetName(choices_[to]));
                Assignment a = *current;
                std::replace(a.begin(), a.end(), from, to);
                const Trial* t = measure(a, false);
                if (t == nullptr) return false;
                if (better(*t, trials_.at(*current), goal)) {
                    *current = a;
                    improved = true;
                    break;  // `from` has no line left
                }
            }
        }
        return improved;
    }

    // The Pareto front of everything tried by the model's time and error, cheapest first.
    std::vector<Assignment> front() const {
        std::vector<Assignment> tried;
        std::vector<std::pair<double, double>> points;
        for (const auto& [a, t] : trials_)
            if (t.compiled) {
                tried.push_back(a);
                points.push_back({modelTime(t), t.error});
            }
        // Of variants with the same cost and error (lines whose choices compile alike), one.
        std::vector<Assignment> members;
        std::set<std::pair<double, double>> seen;
        for (const std::size_t i : bench::paretoFront(points))
            if (seen.insert({trials_.at(tried[i]).cost, points[i].second}).second)
                members.push_back(tried[i]);
        std::sort(members.begin(), members.end(), [&](const Assignment& a, const Assignment& b) {
            return trials_.at(a).cost < trials_.at(b).cost;
        });
        return members;
    }

    bool timeAll(const std::vector<Assignment>& members) {
        for (std::size_t i = 0; i < members.size(); ++i) {
            say("timing the front, " + std::to_string(i + 1) + " of " +
                std::to_string(members.size()));
            if (measure(members[i], true) == nullptr) return false;
        }
        return true;
    }

    // The front, its members timed, and the best of them by those times (under --budget; a
    // target error needs no time).
    Status confirm(TuneResult* result) {
        if (status_ != Status::Ok) return status_;
        const std::vector<Assignment> members = front();
        if (!timeAll(members)) return status_;
        measuredChoice_ = true;
        for (std::size_t i = 0; i < members.size(); ++i) {
            const Trial& t = trials_.at(members[i]);
            if (better(t, trials_.at(members[result->chosen]), goal_)) result->chosen = i;
            result->front.push_back({variantOf(members[i]), t.cost, modelTime(t), t.time, t.error});
        }
        return Status::Ok;
    }

    const std::string& shader_;
    const CompileOptions& options_;
    std::unique_ptr<NormalizedShader> normalized_;  // the shader before band-limiting
    const TuneOptions& tune_;
    Evaluator& evaluator_;
    const DiagnosticConsumer& diagnostics_;
    const Clock::time_point start_;
    const Clock::time_point deadline_;
    const Goal goal_;
    std::vector<RuleSet> choices_;
    std::vector<Line> lines_;
    std::vector<float> inputs_;
    Image truth_;
    double tie_ = 0.0;
    double originalCost_ = 1.0;
    CompileResult original_;
    CompileResult supersampled_;  // timed in each round (kSamplesInTheRound)
    double exponent_ = 1.0;       // the cost model: time = exp(intercept) cost^exponent
    double intercept_ = 0.0;
    Status status_ = Status::Ok;
    std::size_t nonFinite_ = 0;
    std::size_t failed_ = 0;
    bool measuredChoice_ = false;
    std::map<Assignment, Trial> trials_;
    std::map<std::vector<std::uint32_t>, double> bySpirv_;  // a compiled kernel -> its error
    // Per line and choice, the change of (error, cost) when that line alone takes it.
    std::map<std::size_t, std::map<std::size_t, std::pair<double, double>>> deltas_;
};

}  // namespace

TuneResult tune(const std::string& shader, const CompileOptions& options,
                const TuneOptions& tuneOptions, Evaluator& evaluator,
                const DiagnosticConsumer& diagnostics) {
    return Search(shader, options, tuneOptions, evaluator, diagnostics).run();
}

}  // namespace blc
