#include "frontend/glsl_compiler.hpp"

#include "frontend/composer.hpp"
#include "frontend/entry_point.hpp"
#include "frontend/source_file.hpp"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <pthread.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <regex>
#include <sstream>

namespace blc::frontend {
namespace {

namespace fs = std::filesystem;

void initializeGlslang() {
    static std::once_flag once;
    std::call_once(once, [] { glslang::InitializeProcess(); });
}

// glslang walks its syntax tree recursively, a frame pair per operand: a sum of 30,000 terms
// overflowed the usual 8 MiB stack. Its calls run on a thread with this much stack (reserved
// address space; only what is used is backed), enough for a few hundred thousand terms.
constexpr std::size_t kGlslangStack = std::size_t{1} << 30;

// Runs `work` on a thread with kGlslangStack of stack, and waits for it; on this thread if no
// such thread can be made.
void onLargeStack(const std::function<void()>& work) {
    pthread_attr_t attributes;
    pthread_t thread;
    auto run = [](void* w) -> void* {
        (*static_cast<const std::function<void()>*>(w))();
        return nullptr;
    };
    const bool made =
        pthread_attr_init(&attributes) == 0 &&
        pthread_attr_setstacksize(&attributes, kGlslangStack) == 0 &&
        pthread_create(&thread, &attributes, run, const_cast<std::function<void()>*>(&work)) == 0;
    pthread_attr_destroy(&attributes);
    if (made)
        pthread_join(thread, nullptr);
    else
        work();
}

// Resolves #include "x" next to the including file, then in the -I directories, and
// #include <x> in the -I directories only; records every file it reads, and where it was
// included.
class Includer : public glslang::TShader::Includer {
public:
    Includer(const std::string& userFile, const std::vector<std::string>& dirs,
             std::vector<std::string>* dependencies, SourceIndex* sources)
        : userFile_(userFile), dirs_(dirs), dependencies_(dependencies), sources_(sources) {}

    IncludeResult* includeLocal(const char* header, const char* includer, size_t) override {
        const fs::path beside = from(includer).parent_path() / header;
        if (IncludeResult* r = tryOpen(beside, header, includer)) return r;
        return includeSystem(header, includer, 0);
    }

    IncludeResult* includeSystem(const char* header, const char* includer, size_t) override {
        for (const std::string& dir : dirs_)
            if (IncludeResult* r = tryOpen(fs::path(dir) / header, header, includer)) return r;
        return nullptr;
    }

    void releaseInclude(IncludeResult* result) override {
        if (result == nullptr) return;
        delete static_cast<std::string*>(result->userData);
        delete result;
    }

private:
    // glslang names no includer for the top-level string, which is the user's file.
    fs::path from(const char* includer) const {
        return *includer != '\0' ? fs::path(includer) : fs::path(userFile_);
    }

    IncludeResult* tryOpen(const fs::path& path, const char* header, const char* includer) {
        std::error_code ec;
        if (!fs::is_regular_file(path, ec)) return nullptr;
        std::ifstream in(path, std::ios::binary);
        if (!in) return nullptr;
        std::ostringstream text;
        text << in.rdbuf();
        auto* content = new std::string(text.str());
        const std::string name = path.lexically_normal().string();
        dependencies_->push_back(name);
        const std::string site = from(includer).string();
        sources_->addFile(*content, name);
        sources_->addInclude(name, site, header);
        return new IncludeResult(name, content->data(), content->size(), content);
    }

    const std::string& userFile_;
    const std::vector<std::string>& dirs_;
    std::vector<std::string>* dependencies_;
    SourceIndex* sources_;
};

// glslang's "not supported in this stage" for constructs blc refuses on purpose.
const std::vector<std::pair<std::string, std::string>>& refusedConstructs() {
    static const std::vector<std::pair<std::string, std::string>> table = {
        {"discard",
         "'discard' is not supported: the band-limited shader returns a value for every input; "
         "return a value instead (e.g. 0.0, or a coverage mask in an extra channel)"},
        {"demote",
         "'demote' is not supported: the band-limited shader returns a value for every input; "
         "return a value instead (e.g. 0.0, or a coverage mask in an extra channel)"},
    };
    return table;
}

// glslang's messages that need blc's words: the recursion it found, with the calls from the
// lines after it ("    f(f1; calling f(f1;"); the wrapper's workgroup size that the shader's own
// layout(local_size_x = ...) contradicts.
void explain(Diagnostic& d, const std::vector<std::string>& log, std::size_t at,
             const std::string& userFile) {
    if (d.message.find("Recursion detected") != std::string::npos) {
        static const std::regex call(R"(^ +(\w+)\([^ ]* calling (\w+)\()");
        std::string calls;
        std::smatch m;
        for (std::size_t i = at + 1; i < log.size() && std::regex_search(log[i], m, call); ++i)
            calls += (calls.empty() ? "" : ", ") + m[1].str() + " calls " + m[2].str();
        d.file = userFile;
        d.message = "recursion" + (calls.empty() ? std::string() : ": " + calls) +
                    " (GLSL allows none, not even in a function the entry does not call)";
    } else if (d.file == kWrapperName && d.message.find("local_size") != std::string::npos) {
        d.file = userFile;
        d.line = 0;
        std::ifstream source(userFile);  // the shader's line that declares it
        std::string text;
        static const std::regex declaration(R"(^\s*layout\s*\(.*local_size_)");
        for (unsigned n = 1; std::getline(source, text); ++n)
            if (std::regex_search(text, declaration)) {
                d.line = n;
                break;
            }
        d.message =
            "the shader declares a workgroup size (layout(local_size_x = ...) in;): blc's "
            "kernels declare their own, remove it";
    }
}

// Turns glslang's info log ("ERROR: file:line: 'token' : message") into diagnostics.
Status reportLog(const std::string& log, const std::string& userFile,
                 const DiagnosticConsumer& sink) {
    static const std::regex located(R"(^(ERROR|WARNING): (.+?):(-?\d+): (.*)$)");
    static const std::regex sourceNumber(R"(^\d+$)");
    static const std::regex unlocated(R"(^(ERROR|WARNING): (.*)$)");
    static const std::regex summary(R"(^\d+ compilation errors?\.|^'' : compilation terminated)");
    Status status = Status::Ok;
    std::istringstream lines(log);
    std::string line;
    std::smatch m;
    std::vector<std::string> all;
    while (std::getline(lines, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        all.push_back(line);
    }
    for (std::size_t i = 0; i < all.size(); ++i) {
        line = all[i];
        Diagnostic d;
        if (std::regex_match(line, m, located)) {
            // A line glslang counted past 2^31 after a #line directive is unknown (0); a
            // "#line N S" names source string S, which can only be the user's file.
            const long number = std::stol(m[3].str());
            const std::string file = m[2].str();
            d = {Severity::Error, std::regex_match(file, sourceNumber) ? userFile : file,
                 number > 0 ? static_cast<unsigned>(number) : 0U, 0, m[4].str()};
        } else if (std::regex_match(line, m, unlocated)) {
            d = {Severity::Error, userFile, 0, 0, m[2].str()};
        } else {
            continue;  // summaries and continuation lines of multi-line messages
        }
        if (std::regex_search(d.message, summary)) continue;
        explain(d, all, i, userFile);
        // glslang gives no column: the token it names is found on its line.
        static const std::regex token(R"(^'([^']+)' :)");
        if (std::smatch t; std::regex_search(d.message, t, token)) d.token = t[1].str();
        // "'' :  syntax error" has no token to name; glslang pads some messages with blanks.
        if (d.message.rfind("'' : ", 0) == 0) d.message.erase(0, 5);
        static const std::regex padding("^ +| +$");
        d.message = std::regex_replace(d.message, padding, "");
        d.severity = m[1].str() == "ERROR" ? Severity::Error : Severity::Warning;
        if (d.severity == Severity::Error) {
            if (status == Status::Ok) status = Status::GlslError;
            for (const auto& [token, text] : refusedConstructs())
                if (d.message.rfind("'" + token + "' : not supported in this stage", 0) == 0) {
                    d.message = text;
                    status = Status::Unsupported;
                }
            // dFdx, fwidth, ...: the wrapper is a compute shader, which has no derivatives.
            static const std::regex derivative(
                R"(^'(\w+)' : required extension not requested: GL_NV_compute_shader_derivatives)");
            if (std::smatch name; std::regex_search(d.message, name, derivative)) {
                d.message = "'" + name[1].str() +
                            "' is not supported: a screen-space derivative needs the neighbouring "
                            "pixels, and blc evaluates the shader one point at a time; the "
                            "band-limited variant does the filtering that a derivative-based "
                            "filter approximates, so leave the filter out, or pass the footprint "
                            "in as a parameter";
                status = Status::Unsupported;
            }
        }
        sink(d);
    }
    return status;
}

std::unique_ptr<glslang::TShader> makeShader(const char** text) {
    auto shader = std::make_unique<glslang::TShader>(EShLangCompute);
    shader->setStrings(text, 1);
    shader->setEnvInput(glslang::EShSourceGlsl, EShLangCompute, glslang::EShClientVulkan, 100);
    shader->setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_1);
    shader->setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_3);
    return shader;
}

constexpr auto kMessages =
    static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules | EShMsgDebugInfo);

Status findEntryHere(const GlslInput& input, EntrySignature* entry,
                     std::vector<std::string>* dependencies, const DiagnosticConsumer& sink) {
    initializeGlslang();
    const char* text = input.text.c_str();
    auto shader = makeShader(&text);
    Includer includer(input.userFile, input.options->includeDirs, dependencies, input.sources);
    const bool parsed = shader->parse(GetDefaultResources(), 450, false, kMessages, includer);
    const Status logStatus = reportLog(shader->getInfoLog(), input.userFile, sink);
    if (!parsed) return logStatus == Status::Ok ? Status::GlslError : logStatus;
    return analyzeEntry(*shader->getIntermediate(), input.options->entry, input.userFile,
                        input.options->smooth, entry, sink);
}

Status generateSpirvHere(const GlslInput& input, std::vector<std::uint32_t>* spirv,
                         const DiagnosticConsumer& sink) {
    initializeGlslang();
    const char* text = input.text.c_str();
    auto shader = makeShader(&text);
    std::vector<std::string> ignored;
    Includer includer(input.userFile, input.options->includeDirs, &ignored, input.sources);
    // The first parse already reported the user's warnings: report errors only, with their
    // notes.
    bool afterError = false;
    const DiagnosticConsumer errorsOnly = [&](const Diagnostic& d) {
        if (d.severity != Severity::Note) afterError = d.severity == Severity::Error;
        if (afterError) sink(d);
    };
    const auto messages = static_cast<EShMessages>(
        kMessages | (input.keepUncalled ? EShMsgKeepUncalled : EShMsgDefault));
    if (!shader->parse(GetDefaultResources(), 450, false, messages, includer)) {
        const Status s = reportLog(shader->getInfoLog(), input.userFile, errorsOnly);
        return s == Status::Ok ? Status::GlslError : s;
    }
    glslang::TProgram program;
    program.addShader(shader.get());
    if (!program.link(messages)) {
        const Status s = reportLog(program.getInfoLog(), input.userFile, errorsOnly);
        return s == Status::Ok ? Status::GlslError : s;
    }
    glslang::SpvOptions options;
    options.generateDebugInfo = true;
    options.disableOptimizer = true;
    spv::SpvBuildLogger logger;
    glslang::GlslangToSpv(*program.getIntermediate(EShLangCompute), *spirv, &logger, &options);
    const std::string log = logger.getAllMessages();
    if (log.find("error") != std::string::npos) {
        sink({Severity::Error, "", 0, 0, "glslang could not generate SPIR-V: " + log});
        return Status::Internal;
    }
    return Status::Ok;
}

}  // namespace

Status findEntry(const GlslInput& input, EntrySignature* entry,
                 std::vector<std::string>* dependencies, const DiagnosticConsumer& sink) {
    Status status = Status::Internal;
    onLargeStack([&] { status = findEntryHere(input, entry, dependencies, sink); });
    return status;
}

Status generateSpirv(const GlslInput& input, std::vector<std::uint32_t>* spirv,
                     const DiagnosticConsumer& sink) {
    Status status = Status::Internal;
    onLargeStack([&] { status = generateSpirvHere(input, spirv, sink); });
    return status;
}

}  // namespace blc::frontend
