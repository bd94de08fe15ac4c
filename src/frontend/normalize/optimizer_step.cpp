// A step that runs public spirv-opt passes, named by their command-line flags: one pass, or a
// run of consecutive ones fused into one optimizer run when nothing looks between them.
#include "frontend/normalize/step.hpp"

#include "ir/binary.hpp"

#include <spirv-tools/optimizer.hpp>

namespace blc::frontend {
namespace {

class OptimizerStep : public Step {
public:
    explicit OptimizerStep(std::vector<std::string> flags) : flags_(std::move(flags)) {}

    std::string name() const override {
        std::string name;
        for (const std::string& flag : flags_) name += (name.empty() ? "" : " ") + flag.substr(2);
        return name;
    }
    const std::vector<std::string>* optimizerFlags() const override { return &flags_; }

    Status run(ir::Module& module, NormalizeContext& context) override {
        spvtools::Optimizer optimizer(SPV_ENV_VULKAN_1_1);
        std::string errors;
        optimizer.SetMessageConsumer(
            [&](spv_message_level_t level, const char*, const spv_position_t&, const char* text) {
                if (level <= SPV_MSG_ERROR) errors += std::string(text) + "\n";
            });
        for (const std::string& flag : flags_)
            if (!optimizer.RegisterPassFromFlag(flag)) {
                context.sink({Severity::Error, "", 0, 0, "unknown spirv-opt pass " + flag});
                return Status::Internal;
            }
        spvtools::OptimizerOptions options;
        options.set_run_validator(false);
        const std::vector<std::uint32_t> input = ir::writeModule(module);
        std::vector<std::uint32_t> output;
        if (!optimizer.Run(input.data(), input.size(), &output, options)) {
            context.sink({Severity::Error, "", 0, 0, "spirv-opt " + name() + " failed: " + errors});
            return Status::Internal;
        }
        ir::ReadResult read = ir::readModule(output);
        if (!read.module) {
            context.sink({Severity::Error, "", 0, 0,
                          "cannot read the output of spirv-opt " + name() + ": " + read.error});
            return Status::Internal;
        }
        module = std::move(*read.module);
        return Status::Ok;
    }

private:
    std::vector<std::string> flags_;
};

}  // namespace

std::unique_ptr<Step> makeOptimizerStep(std::vector<std::string> flags) {
    return std::make_unique<OptimizerStep>(std::move(flags));
}

}  // namespace blc::frontend
