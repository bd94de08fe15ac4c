// A step that runs one public spirv-opt pass, named by its command-line flag.
#include "frontend/normalize/step.hpp"

#include "ir/binary.hpp"

#include <spirv-tools/optimizer.hpp>

namespace blc::frontend {
namespace {

class OptimizerStep : public Step {
public:
    explicit OptimizerStep(std::string flag) : flag_(std::move(flag)) {}

    std::string name() const override { return flag_.substr(2); }

    Status run(ir::Module& module, NormalizeContext& context) override {
        spvtools::Optimizer optimizer(SPV_ENV_VULKAN_1_1);
        std::string errors;
        optimizer.SetMessageConsumer(
            [&](spv_message_level_t level, const char*, const spv_position_t&, const char* text) {
                if (level <= SPV_MSG_ERROR) errors += std::string(text) + "\n";
            });
        if (!optimizer.RegisterPassFromFlag(flag_)) {
            context.sink({Severity::Error, "", 0, 0, "unknown spirv-opt pass " + flag_});
            return Status::Internal;
        }
        spvtools::OptimizerOptions options;
        options.set_run_validator(false);
        const std::vector<std::uint32_t> input = ir::writeModule(module);
        std::vector<std::uint32_t> output;
        if (!optimizer.Run(input.data(), input.size(), &output, options)) {
            context.sink({Severity::Error, "", 0, 0, "spirv-opt " + flag_ + " failed: " + errors});
            return Status::Internal;
        }
        ir::ReadResult read = ir::readModule(output);
        if (!read.module) {
            context.sink({Severity::Error, "", 0, 0,
                          "cannot read the output of spirv-opt " + flag_ + ": " + read.error});
            return Status::Internal;
        }
        module = std::move(*read.module);
        return Status::Ok;
    }

private:
    std::string flag_;
};

}  // namespace

std::unique_ptr<Step> makeOptimizerStep(const std::string& flag) {
    return std::make_unique<OptimizerStep>(flag);
}

}  // namespace blc::frontend
