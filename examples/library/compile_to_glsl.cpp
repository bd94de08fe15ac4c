// compile_to_glsl SHADER OUT: the band-limited GLSL function of SHADER, through blc's library.
// Diagnostics are printed as blc prints them; the exit code is blc's.
#include <blc/compiler.hpp>

#include <fstream>
#include <iostream>

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: compile_to_glsl SHADER.glsl OUT.glsl\n";
        return 1;
    }
    blc::CompileOptions options;
    options.kernel = blc::Kernel::Bandlimited;  // mean and variance through every instruction
    options.exportFunction = true;              // R shade_bl(T p, T p_variance, ...)
    options.glsl = true;                        // ... as GLSL source, in result.glsl
    const blc::CompileResult result = blc::compileFile(
        argv[1], options, [](const blc::Diagnostic& d) { std::cerr << blc::format(d) << '\n'; });
    if (result.status != blc::Status::Ok) return static_cast<int>(result.status);
    std::ofstream(argv[2]) << result.glsl;
    std::cout << "wrote " << result.entry.name << "_bl to " << argv[2] << '\n';
    return 0;
}
