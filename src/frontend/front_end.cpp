#include "frontend/front_end.hpp"

#include "frontend/composer.hpp"
#include "frontend/glsl_compiler.hpp"
#include "frontend/source_file.hpp"

namespace blc::frontend {

Status compileGlsl(const std::string& text, const std::string& name, const CompileOptions& options,
                   SourceIndex* sources, FrontEndOutput* out, const DiagnosticConsumer& sink) {
    out->dependencies = {name};
    sources->addFile(text, name);
    if (!checkIsText(text, name, sink)) return Status::GlslError;
    ComposedSource composed;
    if (!composeSource(text, name, options.defines, &composed, sink)) return Status::GlslError;
    GlslInput input{composed.text, name, &options, sources};
    const Status found = findEntry(input, &out->entry, &out->dependencies, sink);
    if (found != Status::Ok) return found;
    input.text =
        withWrapper(composed, computeWrapper(out->entry, options.kernel, options.exportFunction));
    return generateSpirv(input, &out->spirv, sink);
}

}  // namespace blc::frontend
