# blc_cli_test(NAME EXIT CODE ARGS a b ... [STDIN file] [STDOUT re] [STDERR re] [LINES n]
#              [EXISTS file [EXISTS_MATCH re]] [ABSENT file] [FRESH dir] [MAKES fixture]
#              [NEEDS fixture] [ENV VAR=value] [NUMBERS bound...]
#              [OTHER a b ... [EQUAL i...|all] [DIFFERENT i...|all] [LESS i...]])
# NUMBERS bounds the numbers on stdout, one bound each: '*', 'REF+-TOL', 'LO..HI' or the number.
# OTHER runs blc a second time (same stdin) and compares the numbers of the two stdouts by index
# (from 0).
# Commands that run shaders do so with the Vulkan validation layer on.
set(cli_out ${CMAKE_CURRENT_BINARY_DIR}/cli)
file(MAKE_DIRECTORY ${cli_out})
function(blc_cli_test name)
  cmake_parse_arguments(T "" "EXIT;STDIN;STDOUT;STDERR;LINES;EXISTS;EXISTS_MATCH;ABSENT;FRESH;MAKES;NEEDS;ENV"
                        "ARGS;NUMBERS;OTHER;EQUAL;DIFFERENT;LESS" ${ARGN})
  string(REPLACE ";" "|" args "${T_ARGS}")
  set(defs -DBLC=$<TARGET_FILE:blc_cli> -DARGS=${args} -DEXIT=${T_EXIT})
  foreach(key STDIN STDOUT STDERR LINES EXISTS EXISTS_MATCH ABSENT FRESH)
    if(DEFINED T_${key})
      list(APPEND defs "-D${key}=${T_${key}}")
    endif()
  endforeach()
  foreach(key NUMBERS OTHER EQUAL DIFFERENT LESS)
    if(DEFINED T_${key})
      string(REPLACE ";" "|" joined "${T_${key}}")
      list(APPEND defs "-D${key}=${joined}")
    endif()
  endforeach()
  add_test(NAME cli.${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli.cmake
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.${name} PROPERTIES ENVIRONMENT "BLC_VALIDATION=1;${T_ENV}")
  if(DEFINED T_MAKES)
    set_tests_properties(cli.${name} PROPERTIES FIXTURES_SETUP ${T_MAKES})
  endif()
  if(DEFINED T_NEEDS)
    set_tests_properties(cli.${name} PROPERTIES FIXTURES_REQUIRED ${T_NEEDS})
  endif()
endfunction()

set(demo shaders/default.glsl)
set(inc tests/corpus/include)
blc_cli_test(help EXIT 0 ARGS --help STDOUT "Exit codes:.*3  unsupported construct")
blc_cli_test(no_arguments EXIT 0 ARGS STDOUT "Usage:")
blc_cli_test(version EXIT 0 ARGS --version STDOUT "^blc [0-9]+\\.[0-9]+\\.[0-9]+\n$")
blc_cli_test(unknown_option EXIT 1 ARGS compile ${demo} --entyr=shade LINES 1
  STDERR "^blc: error: unknown option '--entyr=shade'; did you mean '--entry'\\? \\(see 'blc --help'\\)\n$")
blc_cli_test(unknown_command EXIT 1 ARGS compiel ${demo} LINES 1 STDERR "^blc: error: unknown command 'compiel'")
blc_cli_test(missing_input EXIT 1 ARGS compile LINES 1 STDERR "missing input files; usage: blc compile SHADER.glsl")
# -o may not name the shader, by any path to it. (An empty -o '' is refused too, but a CMake list
# cannot pass an empty argument.)
blc_cli_test(output_is_input EXIT 1 ARGS compile ${demo} -o shaders/../${demo} LINES 1
  STDERR "^blc: error: option '-o' names the input 'shaders/default.glsl': it would be overwritten")
blc_cli_test(missing_value EXIT 1 ARGS compile ${demo} -o LINES 1 STDERR "option '-o' needs a value")
# The default scene's band-limited function is some 3,700 instructions: a limit of 1,000 refuses it
# at its largest line, before anything is written.
blc_cli_test(max_bandlimited EXIT 3 ARGS compile ${demo} --max-bandlimited 1000 -o ${cli_out}/max_bandlimited.spv
  ABSENT ${cli_out}/max_bandlimited.spv
  STDERR "^shaders/default.glsl:[0-9]+: error: the band-limited function would have more than 1000 instructions; this line.s code is [0-9]+ of them, the most of any line; .*--rule-at shaders/default.glsl:[0-9]+=li20:box")
# A body over the limit without a loop or a call to blame: refused at its first line, before
# normalization where glslang's code is over 4 times the limit, else after it.
blc_cli_test(body_over_limit_early EXIT 3 ARGS compile tests/cli/points/correlated.glsl --max-unrolled 2
  STDERR "^tests/cli/points/correlated.glsl:3:[0-9]+: error: 'shade' has [0-9]+ instructions as glslang writes it, more than 4 times the limit of 2")
blc_cli_test(body_over_limit EXIT 3 ARGS compile tests/cli/points/correlated.glsl --max-unrolled 8
  STDERR "^tests/cli/points/correlated.glsl:3: error: the shader has [0-9]+ instructions after inlining, more than the limit of 8; write it shorter")
blc_cli_test(bad_max_unrolled EXIT 1 ARGS compile ${demo} --max-unrolled=many LINES 1 STDERR "option .--max-unrolled. needs a number from 1 to [0-9]+, not .many.")
blc_cli_test(missing_file EXIT 1 ARGS compile no/such/file.glsl
  STDERR "^blc: error: cannot read 'no/such/file.glsl': No such file or directory\n1 error generated\\.\n$")
blc_cli_test(stats EXIT 0 ARGS compile ${demo} --mode original
  STDOUT "entry: shade \\(1 parameter, 3 result components\\)\nnormalized: 1 block,")
blc_cli_test(stats_bandlimited EXIT 0 ARGS compile ${demo}
  STDOUT "entry: shade \\(1 parameter, 3 result components\\)\nbandlimited: [0-9]+ blocks?, [0-9]+ instructions")
blc_cli_test(bandlimit_unsupported EXIT 3 ARGS compile tests/corpus/bandlimit/integer_hash.glsl -o ${cli_out}/hash.spv
  ABSENT ${cli_out}/hash.spv
  STDERR "^tests/corpus/bandlimit/integer_hash.glsl:5:30: error: no band-limiting rule for '&' of a varying value \\(bit operations \\(on floats, write mod\\(x, 2.0\\) for x & 1[^\n]*\n        return float\\(\\(cell \\* 73\\) & 1\\).\n                                 \\^\n1 error generated.\n$")
# Its own output path: bandlimit_unsupported checks that hash.spv is not written, in parallel.
blc_cli_test(bandlimit_fallback EXIT 0 ARGS compile tests/corpus/bandlimit/integer_hash.glsl --fallback=mean
  -o ${cli_out}/hash_fallback.spv EXISTS ${cli_out}/hash_fallback.spv
  STDERR "^tests/corpus/bandlimit/integer_hash.glsl:5:30: warning: no band-limiting rule for '&' of a varying value [^\n]*; evaluated at the mean \\(--fallback=mean\\)\n")
# The band-limited checkerboard and its dorn variant, with the original and ground truth to judge
# them by (compare_bandlimited, compare_rules below).
blc_cli_test(render_bandlimited EXIT 0 ARGS render shaders/checkerboard_none.glsl --mode bandlimited --size 48x32
  -o ${cli_out}/bandlimited.exr EXISTS ${cli_out}/bandlimited.exr MAKES checker)
blc_cli_test(render_checker_original EXIT 0 ARGS render shaders/checkerboard_none.glsl --mode original --size 48x32
  -o ${cli_out}/checker_original.exr EXISTS ${cli_out}/checker_original.exr MAKES checker)
blc_cli_test(render_checker_truth EXIT 0 ARGS render shaders/checkerboard_none.glsl --mode groundtruth --spp 64
  --size 48x32 -o ${cli_out}/checker_truth.exr EXISTS ${cli_out}/checker_truth.exr MAKES checker)
blc_cli_test(write_binary EXIT 0 ARGS compile ${demo} -o ${cli_out}/demo.spv EXISTS ${cli_out}/demo.spv)
blc_cli_test(write_assembly EXIT 0 ARGS compile ${demo} -S -o ${cli_out}/demo.spvasm
  EXISTS ${cli_out}/demo.spvasm EXISTS_MATCH "OpDecorate %shade_bl LinkageAttributes \"shade_bl\" Export")
blc_cli_test(export_signature EXIT 0 ARGS compile ${demo} -S -o -
  STDOUT "%shade_bl = OpFunction %v3float None %[0-9]+\n( *OpNoLine\n)? *%[0-9]+ = OpFunctionParameter %v2float\n *%[0-9]+ = OpFunctionParameter %v2float\n *%[0-9]+ = OpLabel")
blc_cli_test(export_output_variance EXIT 0 ARGS compile ${demo} --output-variance -S -o -
  STDOUT "OpFunctionParameter %v2float\n *%[0-9]+ = OpFunctionParameter %_ptr_Function_v3float\n")
blc_cli_test(export_original EXIT 0 ARGS compile ${demo} --mode original -S -o -
  STDOUT "OpDecorate %shade LinkageAttributes \"shade\" Export")
blc_cli_test(write_kernel EXIT 0 ARGS compile ${demo} --kernel -S -o -
  STDOUT "OpEntryPoint GLCompute %main \"main\"")
blc_cli_test(output_variance_needs_function EXIT 1 ARGS compile ${demo} --kernel --output-variance LINES 1
  STDERR "option '--output-variance' needs --mode bandlimited, and --emit library or glsl")
# --emit glsl and fragment: GLSL that glslangValidator compiles, the function alone in one and
# in a fragment shader of blc's in the other (tests/CMakeLists.txt compiles them).
blc_cli_test(emit_glsl EXIT 0 ARGS compile ${demo} --emit glsl -o ${cli_out}/default_bl.glsl
  EXISTS ${cli_out}/default_bl.glsl MAKES glsl_function
  EXISTS_MATCH "^// shade_bl of shaders/default.glsl, written by blc [^\n]*\n// shade_bl\\(p, p_variance\\) is the mean of shade\\(P\\) for P ~ N\\(p, p_variance\\)[^\n]*\n// GLSL 450[^\n]*\n(.*\n)?vec3 shade_bl\\(vec2 p, vec2 p_variance\\)\n")
blc_cli_test(emit_glsl_output_variance EXIT 0 ARGS compile ${demo} --emit glsl --output-variance -o -
  STDOUT "\nvec3 shade_bl\\(vec2 p, vec2 p_variance, out vec3 variance\\)\n")
blc_cli_test(emit_glsl_original EXIT 0 ARGS compile ${demo} --emit glsl --mode original -o -
  STDOUT "^// shade: the normalized shade of shaders/default.glsl[^\n]*\nvec3 shade\\(vec2 p\\)\n")
blc_cli_test(emit_fragment EXIT 0 ARGS compile ${demo} --emit fragment -o ${cli_out}/default_bl.frag
  EXISTS ${cli_out}/default_bl.frag MAKES fragment_shader
  EXISTS_MATCH "layout\\(location = 0\\) in vec2 p;\nlayout\\(location = 0\\) out vec4 blc_color;\n.*vec2 p_variance = 0.25 \\* \\(dFdx\\(p\\) \\* dFdx\\(p\\) \\+ dFdy\\(p\\) \\* dFdy\\(p\\)\\);\n    vec3 value = shade_bl\\(p, p_variance\\);\n    blc_color = vec4\\(value, 1.0\\);")
blc_cli_test(emit_unknown EXIT 1 ARGS compile ${demo} --emit spirv -o - LINES 1
  STDERR "unknown output 'spirv'; --emit takes library, kernel, glsl or fragment")
blc_cli_test(emit_glsl_assembly EXIT 1 ARGS compile ${demo} --emit glsl -S -o - LINES 1
  STDERR "option '-S' writes SPIR-V assembly; '--emit glsl' and '--emit fragment' write GLSL")
blc_cli_test(emit_fragment_output_variance EXIT 1 ARGS compile ${demo} --emit fragment --output-variance -o -
  LINES 1 STDERR "option '--output-variance' needs --mode bandlimited, and --emit library or glsl")
blc_cli_test(emit_glsl_sampled EXIT 1 ARGS compile ${demo} --emit glsl --mode supersample -o - LINES 1
  STDERR "options '--emit glsl' and '--emit fragment' need --mode bandlimited or original")
blc_cli_test(rules_unknown EXIT 1 ARGS compile ${demo} --rules mc:0 LINES 1
  STDERR "option '--rules' takes blc, blc:independent, blc:linear, dorn, yb18, li20, li20:box, li20:tent, li20:mode, li20:taylor, mc:N \\(N from 1 to 1024\\), gh:K \\(K from 2 to 32\\) or mean, not 'mc:0'")
blc_cli_test(rules_need_bandlimited EXIT 1 ARGS render ${demo} --mode original --rules yb18 -o ${cli_out}/r.png
  LINES 1 STDERR "options '--rules', '--rule-at' and '--variant' need --mode bandlimited")
blc_cli_test(rules_missing_rule EXIT 3 ARGS compile tests/corpus/bandlimit/log_of_input.glsl --rules yb18
  STDERR "log_of_input.glsl:3:[0-9]+: error: no band-limiting rule in the yb18 rules for log\\(\\) of a varying value; use --rules blc")
blc_cli_test(smooth_unknown EXIT 1 ARGS compile tests/corpus/bandlimit/two_inputs.glsl --smooth p,q LINES 4
  STDERR "two_inputs.glsl:3:[0-9]+: error: --smooth names 'q', which is no parameter of 'shade' \\(its parameters: p, t\\)")
blc_cli_test(smooth_export EXIT 0 ARGS compile tests/corpus/bandlimit/two_inputs.glsl --smooth p,t -S -o -
  STDOUT "%shade_bl = OpFunction %float None %[0-9]+\n( *OpNoLine\n)? *%[0-9]+ = OpFunctionParameter %v2float\n *%[0-9]+ = OpFunctionParameter %v2float\n *%[0-9]+ = OpFunctionParameter %float\n *%[0-9]+ = OpFunctionParameter %float\n *%[0-9]+ = OpLabel")
blc_cli_test(render_rules EXIT 0 ARGS render shaders/checkerboard_none.glsl --mode bandlimited --rules dorn
  --size 48x32 -o ${cli_out}/dorn.exr EXISTS ${cli_out}/dorn.exr MAKES checker)
# Band-limiting filters the checkerboard's aliasing: nearer ground truth than the original in rms,
# rms_8bit and max_abs (0.15 against 0.35 in rms, with truth's own noise about 0.035).
blc_cli_test(compare_bandlimited EXIT 0 ARGS compare ${cli_out}/bandlimited.exr ${cli_out}/checker_truth.exr
  NEEDS checker OTHER compare ${cli_out}/checker_original.exr ${cli_out}/checker_truth.exr LESS 0 1 3)
# --rules dorn changes the image (were it ignored, the rms would print as 0.000000), and it too
# is nearer ground truth than the original.
blc_cli_test(compare_rules EXIT 0 ARGS compare ${cli_out}/dorn.exr ${cli_out}/bandlimited.exr NEEDS checker
  NUMBERS 0.000001..1 * * *)
blc_cli_test(compare_rules_truth EXIT 0 ARGS compare ${cli_out}/dorn.exr ${cli_out}/checker_truth.exr
  NEEDS checker OTHER compare ${cli_out}/checker_original.exr ${cli_out}/checker_truth.exr LESS 0 1 3)
blc_cli_test(assembly_to_stdout EXIT 0 ARGS compile ${demo} -S -o - STDOUT "OpFunctionEnd\n$")
blc_cli_test(entry_option EXIT 0 ARGS compile tests/corpus/include/other_entry.glsl --entry pattern
  STDOUT "entry: pattern")
blc_cli_test(define_option EXIT 0 ARGS compile tests/corpus/include/needs_define.glsl -DBLC_TEST_SCALE=2.0
  --mode original STDOUT "normalized: 1 block")
blc_cli_test(define_missing EXIT 2 ARGS compile tests/corpus/include/needs_define.glsl
  STDERR "^tests/corpus/include/needs_define.glsl:5:22: error: 'BLC_TEST_SCALE' : undeclared identifier")
blc_cli_test(include_dir EXIT 0 ARGS compile tests/corpus/include/uses_include.glsl -I ${inc}/lib
  --mode original STDOUT "normalized: 1 block")
# -MD -MF: a make rule naming the output, the shader and its include.
blc_cli_test(depfile EXIT 0 ARGS compile tests/corpus/include/uses_include.glsl -I ${inc}/lib -MD -MF ${cli_out}/uses_include.d
  -o ${cli_out}/uses_include.spv EXISTS ${cli_out}/uses_include.d
  EXISTS_MATCH "^[^\n]*/uses_include.spv: tests/corpus/include/uses_include.glsl tests/corpus/include/lib/stripes.glsl\n$")
blc_cli_test(depfile_attached EXIT 0 ARGS compile tests/corpus/include/uses_include.glsl -I ${inc}/lib -MF${cli_out}/attached.d
  -o ${cli_out}/attached.spv EXISTS ${cli_out}/attached.d
  EXISTS_MATCH "^[^\n]*/attached.spv: tests/corpus/include/uses_include.glsl tests/corpus/include/lib/stripes.glsl\n$")
blc_cli_test(depfile_needs_output EXIT 1 ARGS compile tests/corpus/include/uses_include.glsl -MD LINES 1
  STDERR "options '-MD' and '-MF' need an output file")
blc_cli_test(include_error_location EXIT 2 ARGS compile tests/corpus/include/uses_broken_include.glsl -I${inc}/lib
  STDERR "^tests/corpus/include/lib/broken.glsl:4:5: error: .*tests/corpus/include/uses_broken_include.glsl:4:11: note: 'broken.glsl' is included here\n    #include \"broken.glsl\"\n              \\^\n")
blc_cli_test(print_after_all EXIT 0 ARGS compile ${demo} --print-after-all -o ${cli_out}/p.spv
  STDERR "; ---- after glslang ----.*; ---- after merge-return ----.*; ---- after flatten-branches ----")

# render, eval and compare.
set(points tests/cli/points)
blc_cli_test(render_png EXIT 0 ARGS render ${demo} --mode original --size 48x32 -o ${cli_out}/original.png
  EXISTS ${cli_out}/original.png MAKES images)
blc_cli_test(render_groundtruth EXIT 0 ARGS render ${demo} --mode groundtruth --spp 64 --size 48x32
  -o ${cli_out}/truth.exr --error-image ${cli_out}/truth_error.exr EXISTS ${cli_out}/truth_error.exr MAKES images
  STDOUT "^standard error: mean [0-9.e-]+, max [0-9.e-]+ \\(per pixel and channel, 64 samples\\)\n$")
blc_cli_test(render_small EXIT 0 ARGS render ${demo} --mode supersample --spp 4 --size 24x16
  -o ${cli_out}/small.png EXISTS ${cli_out}/small.png MAKES images)
blc_cli_test(render_time EXIT 0 ARGS render ${demo} --mode supersample --spp 4 --size 32x16 --time -o ${cli_out}/t.png
  STDOUT "^time: [0-9.]+ ms per frame, [0-9.]+ ns per pixel \\(supersample, median of 7 warm dispatches on llvmpipe")
blc_cli_test(render_scene EXIT 0 ARGS render shaders/circles_ripples.glsl -DHEIGHT_SCALE=3.0 --mode original
  --size 48x32 -o ${cli_out}/circles.png EXISTS ${cli_out}/circles.png MAKES scene)
blc_cli_test(render_scene_default EXIT 0 ARGS render shaders/circles_ripples.glsl --mode original
  --size 48x32 -o ${cli_out}/circles_default.png EXISTS ${cli_out}/circles_default.png MAKES scene)
# -DHEIGHT_SCALE=3.0 reaches the scene's include (the default is 1): the images differ.
blc_cli_test(compare_define EXIT 0 ARGS compare ${cli_out}/circles.png ${cli_out}/circles_default.png NEEDS scene
  NUMBERS 0.000001..1 * * *)
blc_cli_test(render_bad_size EXIT 1 ARGS render ${demo} --mode original --size 48x0 -o ${cli_out}/x.png
  LINES 1 STDERR "option '--size' needs WIDTHxHEIGHT, such as 480x320, not '48x0'")
blc_cli_test(render_bad_spp EXIT 1 ARGS render ${demo} --mode supersample --spp 0 -o ${cli_out}/x.png
  LINES 1 STDERR "option '--spp' needs a number from 1 to 1048576, not '0'")
blc_cli_test(render_spp_needs_sampling EXIT 1 ARGS render ${demo} --mode original --spp 4 -o ${cli_out}/x.png
  LINES 1 STDERR "option '--spp' needs --mode supersample or --mode groundtruth")
blc_cli_test(render_bad_mode EXIT 1 ARGS render ${demo} --mode fancy -o ${cli_out}/x.png
  LINES 1 STDERR "unknown mode 'fancy'; the modes are original, supersample, groundtruth and bandlimited")
blc_cli_test(render_needs_output EXIT 1 ARGS render ${demo} --mode original LINES 1 STDERR "render needs an output image")
blc_cli_test(render_missing_file EXIT 1 ARGS render no/such.glsl --mode original -o ${cli_out}/x.png
  STDERR "^blc: error: cannot read 'no/such.glsl': No such file or directory\n" ABSENT ${cli_out}/x.png)
blc_cli_test(render_unknown_format EXIT 1 ARGS render ${demo} --mode original --size 8x8 -o ${cli_out}/x.xyz
  STDERR "cannot write '${cli_out}/x.xyz': unknown image format \\(use .png or .exr\\)" ABSENT ${cli_out}/x.xyz)
blc_cli_test(render_needs_vec2 EXIT 2 ARGS render tests/corpus/normalize/28_scalar_input.glsl --mode original -o ${cli_out}/x.png
  STDERR "render needs an entry function of one vec2, the pixel position.*this one is 'float shade\\(float\\)'")
blc_cli_test(render_no_such_device EXIT 5 ARGS render ${demo} --mode original --device "no such GPU" -o ${cli_out}/x.png
  STDERR "^blc: error: no Vulkan device named 'no such GPU' found\n")
blc_cli_test(render_no_lavapipe EXIT 5 ARGS render ${demo} --mode original -o ${cli_out}/x.png
  ENV VK_DRIVER_FILES=/nonexistent/lvp_icd.json ABSENT ${cli_out}/x.png
  STDERR "^blc: error: cannot create a Vulkan instance \\(VkResult -9, ErrorIncompatibleDriver\\): is a Vulkan driver installed\\?")
blc_cli_test(render_nan_sigma EXIT 1 ARGS render ${demo} --mode original --sigma nan -o ${cli_out}/x.png
  LINES 1 STDERR "option '--sigma' needs a number from 0 to 1e\\+06, not 'nan'")
blc_cli_test(render_too_large EXIT 1 ARGS render ${demo} --mode original --size 99999x99999 -o ${cli_out}/x.png
  LINES 1 STDERR "option '--size' allows at most 4194304 pixels, not 99999x99999")
blc_cli_test(render_error_image_unwritable EXIT 1 ARGS render ${demo} --mode groundtruth --spp 4 --size 8x8
  -o ${cli_out}/kept_apart.png --error-image no/such/dir/e.exr ABSENT ${cli_out}/kept_apart.png
  STDERR "cannot write 'no/such/dir/e.exr'")
# A fourth channel is data, not alpha: PNG and EXR agree to 8-bit rounding.
blc_cli_test(render_vec4_png EXIT 0 ARGS render tests/corpus/normalize/17_swizzle_read_write.glsl --mode original
  --size 64x32 -o ${cli_out}/rgba.png EXISTS ${cli_out}/rgba.png MAKES rgba)
blc_cli_test(render_vec4_exr EXIT 0 ARGS render tests/corpus/normalize/17_swizzle_read_write.glsl --mode original
  --size 64x32 -o ${cli_out}/rgba.exr EXISTS ${cli_out}/rgba.exr MAKES rgba)
blc_cli_test(compare_vec4 EXIT 0 ARGS compare ${cli_out}/rgba.png ${cli_out}/rgba.exr NEEDS rgba
  STDOUT "^rms 0.00[01][0-9]+\nrms_8bit [0-9.]+\npsnr [0-9.]+ dB\nmax_abs 0.00[01]")
blc_cli_test(compile_rejects_render_option EXIT 1 ARGS compile ${demo} --spp 4 LINES 1
  STDERR "option '--spp' does not apply to 'compile'")

blc_cli_test(eval_original EXIT 0 ARGS eval ${points}/affine.glsl --mode original STDIN ${points}/affine.txt
  STDOUT "^5 2\n-1 -0.375\n0.5 0\n$")
# Ground truth prints the means, then their standard errors. At (0.5, -0.75) with variances 1/4,
# x + 2y ~ N(-1, 1.25), and xy has mean -0.375 and variance 0.5^2/4 + 0.75^2/4 + 1/16 = 0.265625.
# Independent samples would give standard errors sigma / sqrt(256) = 0.0699 and 0.0322 (the
# Halton points do better): the means lie within 4 of those of the exact values, and each
# printed standard error is above 0 (the samples differ) and below 1.5 times those (its 16 batches
# estimate it to about 18%, so 1.5 is 2.8 such errors above; the lower bound and a missing
# division by sqrt(16), 4 times larger, are far outside).
blc_cli_test(eval_groundtruth EXIT 0 ARGS eval ${points}/affine.glsl --mode groundtruth --spp 256 STDIN ${points}/affine.txt
  STDOUT "^[^\n]*\n[^\n]*\n[^\n]*\n$"
  NUMBERS 5 2 0 0  -1+-0.2795 -0.375+-0.1289 0.000001..0.1048 0.000001..0.0483  0.5 0 0 0)
blc_cli_test(eval_float_input EXIT 0 ARGS eval tests/corpus/normalize/28_scalar_input.glsl --mode supersample STDIN ${points}/scalar.txt
  STDOUT "^[0-9.e-]+\n[0-9.e-]+\n$")
blc_cli_test(eval_malformed EXIT 1 ARGS eval ${points}/affine.glsl --mode original STDIN ${points}/malformed.txt
  STDOUT "^$" STDERR "^<stdin>:2: error: expected 4 numbers \\(2 means, then 2 variances, for vec2 shade\\(vec2\\)\\), found 3\n<stdin>:3: error: not a number in '1 2 x 0'\n<stdin>:4: error: a variance is negative or not a number\n3 errors generated.\n$")
# A finite number beyond float's range would read as inf: refused with its line.
blc_cli_test(eval_beyond_float EXIT 1 ARGS eval ${points}/worked_example.glsl --mode original
  STDIN ${points}/beyond_float.txt STDOUT "^$"
  STDERR "^<stdin>:2: error: '1e39' is beyond float's range \\(3.4e38\\); write inf for infinity\n1 error generated.\n$")
# --fallback=mean (README): at the means pow(2, 3) = 8 and pow(3, 3) = 27, and Dorn's variance,
# the square of the varying operands' mean deviation: ((0.2 + 0.3) / 2)^2 = 0.0625 for both
# operands varying, 0.3^2 = 0.09 for the exponent alone. Float32: pow within a few ulp (4 ulp of
# 8 and of 27: 4e-6, 8e-6), the variances' square roots and squares 4 ulp (2e-8, 3e-8).
blc_cli_test(fallback_variance EXIT 0 ARGS eval ${points}/fallback.glsl --mode bandlimited --fallback=mean
  STDIN ${points}/fallback.txt NUMBERS 8+-4e-6 27+-8e-6 0.0625+-2e-8 0.09+-3e-8
  STDERR "^tests/cli/points/fallback.glsl:4:[0-9]+: warning: no band-limiting rule for pow\\(\\) with a varying exponent")

blc_cli_test(compare_same EXIT 0 ARGS compare ${cli_out}/original.png ${cli_out}/original.png NEEDS images
  STDOUT "^rms 0.000000\nrms_8bit 0.000000\npsnr inf dB\nmax_abs 0.000000\n$")
blc_cli_test(compare_heatmap EXIT 0 ARGS compare ${cli_out}/original.png ${cli_out}/truth.exr --heatmap ${cli_out}/heat.png
  NEEDS images EXISTS ${cli_out}/heat.png STDOUT "^rms 0.[0-9]+\nrms_8bit 0.[0-9]+\npsnr [0-9.]+ dB\nmax_abs 0.[0-9]+\n$")
# The heatmap's colours (README: black-red-yellow-white, white at --heatmap-max): black against
# mid-grey errs by 0.5 in every pixel and channel, which is white at the default 0.25 and, at
# --heatmap-max 1, halfway along: red and half green. Each heatmap equals a constant image of that
# colour (both PNG, rounded alike): rms 0.
blc_cli_test(render_black EXIT 0 ARGS render ${points}/constant.glsl -DCOLOR=0.0 --mode original --size 8x4
  -o ${cli_out}/black.exr EXISTS ${cli_out}/black.exr MAKES colours)
blc_cli_test(render_grey EXIT 0 ARGS render ${points}/constant.glsl -DCOLOR=0.5 --mode original --size 8x4
  -o ${cli_out}/grey.exr EXISTS ${cli_out}/grey.exr MAKES colours)
blc_cli_test(render_white EXIT 0 ARGS render ${points}/constant.glsl -DCOLOR=1.0 --mode original --size 8x4
  -o ${cli_out}/white.png EXISTS ${cli_out}/white.png MAKES colours)
blc_cli_test(render_orange EXIT 0 ARGS render ${points}/constant.glsl -DCOLOR=1.0,0.5,0.0 --mode original
  --size 8x4 -o ${cli_out}/orange.png EXISTS ${cli_out}/orange.png MAKES colours)
blc_cli_test(compare_heatmap_white EXIT 0 ARGS compare ${cli_out}/black.exr ${cli_out}/grey.exr
  --heatmap ${cli_out}/heat_white.png EXISTS ${cli_out}/heat_white.png NEEDS colours MAKES heatmaps
  NUMBERS 0.5 * * 0.5)
blc_cli_test(compare_heatmap_half EXIT 0 ARGS compare ${cli_out}/black.exr ${cli_out}/grey.exr --heatmap-max 1
  --heatmap ${cli_out}/heat_half.png EXISTS ${cli_out}/heat_half.png NEEDS colours MAKES heatmaps)
blc_cli_test(heatmap_white EXIT 0 ARGS compare ${cli_out}/heat_white.png ${cli_out}/white.png NEEDS heatmaps
  NUMBERS 0 0 * 0)
blc_cli_test(heatmap_half EXIT 0 ARGS compare ${cli_out}/heat_half.png ${cli_out}/orange.png NEEDS heatmaps
  NUMBERS 0 0 * 0)
blc_cli_test(compare_shapes_differ EXIT 1 ARGS compare ${cli_out}/original.png ${cli_out}/small.png NEEDS images
  STDERR "the images differ in shape: 48x32x3 and 24x16x3")
blc_cli_test(compare_unreadable EXIT 1 ARGS compare no/such.png ${cli_out}/original.png NEEDS images
  STDERR "^blc: error: cannot read image 'no/such.png': No such file or directory\n")
blc_cli_test(compare_not_an_image EXIT 1 ARGS compare ${demo} ${cli_out}/original.png NEEDS images
  STDERR "^blc: error: cannot read image 'shaders/default.glsl': ")
blc_cli_test(compare_needs_two EXIT 1 ARGS compare ${cli_out}/original.png LINES 1
  STDERR "missing input files; usage: blc compare A B")
blc_cli_test(render_cache_stores EXIT 0 ARGS render ${demo} --mode groundtruth --spp 16 --size 16x8 --cache ${cli_out}/cache
  -o ${cli_out}/cached.png FRESH ${cli_out}/cache MAKES cache STDOUT "16 samples\\)\n$")
blc_cli_test(render_cache_reads EXIT 0 ARGS render ${demo} --mode groundtruth --spp 16 --size 16x8 --cache ${cli_out}/cache
  -o ${cli_out}/cached.png NEEDS cache STDOUT "16 samples, from the cache\\)\n$")
blc_cli_test(compile_exact EXIT 0 ARGS compile ${demo} --exact -S -o - STDOUT "OpDecorate %[0-9a-z_]+ NoContraction")
blc_cli_test(smooth_eval EXIT 0 ARGS eval tests/corpus/bandlimit/two_inputs.glsl --mode bandlimited --smooth t
  STDIN ${points}/two_inputs_smooth_t.txt STDOUT "^4.5 2.25\n$")
# M p: blc's variance through the squared entries (4 vx, vx + 9 vy) = (2, 2.75); Dorn's
# deviations through |M|: (2 sqrt(vx), sqrt(vx) + 3 sqrt(vy)), squared: (2, 4.8713203). blc
# carries deviations too (sqrt(v)^2 rounds: 1.99999988): float32 rounds the square root, the
# product and the square each by half an ulp, so within 4 ulp relative (2.4e-7) of the value.
blc_cli_test(linear_map_blc EXIT 0 ARGS eval ${points}/linear_map.glsl --mode bandlimited
  STDIN ${points}/linear_map.txt STDOUT "^[^ ]+ [^ ]+ [^ ]+ [^ ]+\n$" NUMBERS 2 4 2+-5e-7 2.75+-7e-7)
# Correlated factors: blc's product is exact (m (2 - m) - v, variance 0.033), blc:independent's
# misses the covariance, and --rule-at switches it for one line. Each value exact to within
# 5e-6, far below the 0.055 that tells the two apart.
blc_cli_test(correlated_product EXIT 0 ARGS eval ${points}/correlated.glsl --mode bandlimited
  STDIN ${points}/correlated.txt NUMBERS 0.8225+-5e-6 0.033+-5e-6)
blc_cli_test(independent_product EXIT 0 ARGS eval ${points}/correlated.glsl --mode bandlimited
  --rules blc:independent STDIN ${points}/correlated.txt
  NUMBERS 0.8775+-5e-6 0.1265+-5e-6)
blc_cli_test(independent_at_line EXIT 0 ARGS eval ${points}/correlated.glsl --mode bandlimited
  --rule-at correlated.glsl:3=blc:independent STDIN ${points}/correlated.txt
  NUMBERS 0.8775+-5e-6 0.1265+-5e-6)
blc_cli_test(linear_map_dorn EXIT 0 ARGS eval ${points}/linear_map.glsl --mode bandlimited --rules dorn
  STDIN ${points}/linear_map.txt STDOUT "^[^ ]+ [^ ]+ [^ ]+ [^ ]+\n$" NUMBERS 2 4 2+-5e-7 4.8713203+-1.2e-6)
add_test(NAME cli.bench_smoke
  COMMAND ${CMAKE_COMMAND} -DBLC=$<TARGET_FILE:blc_cli> -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/bench_smoke.cmake
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.bench_smoke PROPERTIES FIXTURES_SETUP bench_report)
# The report bench_smoke wrote, as a browser shows it (headless Chromium).
add_test(NAME cli.report_browser
  COMMAND ${CMAKE_COMMAND} -DREPORT=${CMAKE_CURRENT_BINARY_DIR}/cli/bench
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/report_browser.cmake)
set_tests_properties(cli.report_browser PROPERTIES FIXTURES_REQUIRED bench_report)
# Lengths of vectors bound the scenes' R.V to [-1, 1], and pow takes Rule #1 on it.
blc_cli_test(report_reflection EXIT 0 ARGS compile shaders/checkerboard_bumps.glsl --report
  STDOUT "lighting.glsl:22: [^\n]*\n(    [^\n]*\n)*    '-'  vec3  range \\[-1, 1\\][^\n]*\n  shaders/plane/lighting.glsl:23: 3 instructions[^\n]*\n    dot\\(\\)  float  range \\[-1.00001, 1.00001\\][^\n]*\n    max\\(\\)  float  range \\[0, 1.00001\\][^\n]*\n    pow\\(\\)  float  range [^\n]* argument within the domain \\[0, 1.00001\\]  rule 'box kernel, or the truncated Gaussian on a base bounded above, or over the normal above a max's cut'")
# The benchmark's variant names the specular line of the scenes' lighting: its three varying
# instructions take li20:taylor, and every other line keeps blc. The report is per source line:
# each line's total cost, then its instructions grouped by kind, range and rule.
blc_cli_test(bench_specular_variant EXIT 0 ARGS compile shaders/checkerboard_bumps.glsl
  --variant bench/specular_taylor.json --report
  STDOUT "^rules \\(blc\\) for [0-9]+ varying instructions on [0-9]+ source lines:\n(  [^\n]*: [0-9]+ instructions?, cost [0-9]+\n(    [^\n]*' of blc \\([^\n]*\n)+)+  shaders/plane/lighting.glsl:23: 3 instructions, cost 76\n    [^\n]*' of li20:taylor \\([^\n]*\n    [^\n]*' of li20:taylor \\([^\n]*\n    pow\\(\\) [^\n]* rule 'Taylor expansion of the expression \\(Rule #3\\), else Rule #1' of li20:taylor \\([^\n]*\n(  [^\n]*: [0-9]+ instructions?, cost [0-9]+\n(    [^\n]*' of blc \\([^\n]*\n)+)+$")
# The kernel figure: the largest error over the 121 means m = -3, -2.95, ..., 3 at v = 1/4, printed
# to 3 significant digits. Computed independently in double precision from the closed forms
# (yb18: x^2's Gaussian composed with exp or sin; the box: docs/rules.md's renormalised box,
# cut at the bound and widened on the far side; exact: E[e^(-kX^2)] = (1 + 2kv)^(-1/2)
# e^(-k m^2 / (1 + 2kv)), E[sin X^2] = Im (1 - 2iv)^(-1/2) e^(i m^2 / (1 - 2iv))), the
# errors are 0.0914794, 0.778714 and 0.172776 (yb18), 0.0305249, 0.0351778 and 0.270372 (box):
# each within half a unit in its third significant digit, and float32's 1e-6 more. Rule #1's
# truncated Gaussian's largest error is 0.0148664, at m = +-1.8 (the fit computed independently,
# which the runtime matches to 2e-8 there).
blc_cli_test(bench_kernels EXIT 0 ARGS bench --kernels -o ${cli_out}/kernels
  STDOUT "\\| function \\| li20 \\| li20:box \\| li20:tent \\| yb18 \\|\n\\|---\\|---\\|---\\|---\\|---\\|\n\\| exp\\(-\\(x \\* x\\)\\) \\|[^\n]*\n\\| exp\\(-2.0 \\* \\(x \\* x\\)\\) \\|[^\n]*\n\\| sin\\(x \\* x\\) \\|"
  NUMBERS 0.0148664+-6e-5 0.0305249+-6e-5 * 0.0914794+-6e-5
          * 0.0351778+-6e-5 * 0.778714+-6e-4
          * 0.270372+-6e-4 * 0.172776+-6e-4)
blc_cli_test(bench_kernels_no_shaders EXIT 1 ARGS bench --kernels shaders/default.glsl -o ${cli_out}/k
  LINES 1 STDERR "bench --kernels takes no shaders")
blc_cli_test(bench_needs_output EXIT 1 ARGS bench shaders/default.glsl LINES 1
  STDERR "bench needs a directory for its report: -o DIR")
blc_cli_test(bench_methods_unknown EXIT 1 ARGS bench shaders/default.glsl --methods blc,foo -o ${cli_out}/b
  LINES 1 STDERR "option '--methods' takes rule sets")
# A method's images are named after it: two of one name are refused before anything runs.
blc_cli_test(bench_methods_twice EXIT 1 ARGS bench shaders/default.glsl --methods blc,yb18,blc -o ${cli_out}/b
  LINES 2 STDERR "^blc: error: --methods names 'blc' as another method, the original")
blc_cli_test(bench_methods_missing_shader EXIT 1 ARGS bench shaders/default.glsl --methods blc,nothere.glsl -o ${cli_out}/b
  LINES 2 STDERR "^blc: error: --methods: cannot read the shader 'nothere.glsl'\n")
# DIR/ of hand-written shaders: DIR/SCENE.glsl for each scene, the method named by the directory.
blc_cli_test(bench_handwritten_dir EXIT 0 ARGS bench shaders/checkerboard_none.glsl --size 8x8 --gt-spp 16
  --methods tests/cli/points/handwritten/ -o ${cli_out}/bench_dir FRESH ${cli_out}/bench_dir
  STDOUT "\\| handwritten \\| 1 \\|" EXISTS ${cli_out}/bench_dir/checkerboard_none/handwritten_change.png)
# A hand-written shader stands in for the scene: one that returns a float for a vec3 scene is a
# GLSL error, named at its file.
blc_cli_test(bench_handwritten_shape EXIT 2 ARGS bench shaders/default.glsl --size 8x8 --gt-spp 16
  --methods tests/cli/points/checkerboard_filtered.glsl -o ${cli_out}/b
  STDERR "\ntests/cli/points/checkerboard_filtered.glsl: error: its entry returns 1 component and the scene 'default' 3 components: a hand-written method must return what its scene returns\n")
blc_cli_test(report_ranges EXIT 0 ARGS compile tests/corpus/bandlimit/ranges.glsl --report
  STDOUT "^rules \\(blc\\) for 7 varying instructions on 2 source lines:\n  tests/corpus/bandlimit/ranges.glsl:5: 3 instructions, cost 175\n    fract\\(\\)  float  range \\[0, 1\\]  rule 'erf sum or Fourier series, or the renormalised box on a bounded range' of blc \\(approximate, cost 150\\)\n    '\\*'  float  range \\[0, 2\\][^\n]*\n    sqrt\\(\\)  float  range \\[0, 1.41422\\]  argument within the domain \\[0, 2\\]  rule 'box kernel, or over the normal above a max's cut' of blc \\(approximate, cost 20\\)\n.*log\\(\\)  float  range \\(-inf, inf\\)  argument within the domain none: the argument is never in \\[0, inf\\)")
blc_cli_test(report_needs_bandlimited EXIT 1 ARGS compile tests/corpus/bandlimit/ranges.glsl --report --mode original
  LINES 1 STDERR "option '--report' needs --mode bandlimited")
# A sum of 30,000 terms: glslang's recursive walk of it overflowed an 8 MiB stack (SIGSEGV, no
# message); its calls now run on a thread with a larger stack.
string(REPEAT "x + " 29999 terms)
file(WRITE ${cli_out}/long_sum.glsl "#version 450\nfloat shade(float x) {\n    return ${terms}x;\n}\n")
blc_cli_test(long_sum EXIT 0 ARGS compile ${cli_out}/long_sum.glsl --mode original --stats
  STDOUT "entry: shade \\(1 parameter, 1 result component\\)")
# --time-report: the loader, then glslang, a normalization step, the band-limiting step and the
# validation, each with a time.
blc_cli_test(time_report EXIT 0 ARGS compile ${points}/worked_example.glsl --time-report -o ${cli_out}/timed.spv
  STDERR "before main: loading blc.*compiling, all steps:.*[0-9]    glslang\n.*[0-9]    ssa-rewrite \\([0-9]+ runs\\)\n.*[0-9]    bandlimit\n.*[0-9]    write and validate\n")
# The worked example, exp(-x^2) at m = 1, v = 1/4 (docs/rules.md; exact 0.4192033). Its varying
# instructions are all on line 3, so --rule-at of line 3 acts as --rules would.
# - blc integrates exp(k x^2) against x's Gaussian: the exact E = 0.41920332 and
#   V = e^-1 / sqrt(2) - E^2 = 0.08439862 (float: a few ulp of exponentials below 1, 1e-6).
# - li20's rule is Rule #1's truncated Gaussian (x^2 is bounded below by 0): the N(mu, s^2) whose
#   truncation to (-inf, 0] has -x^2's moments -1.25 and 1.125, fitted independently in double
#   precision, has E[e^U] = 0.4189153 (the method errs by -2.9e-4). The runtime's normal tail
#   (Abramowitz & Stegun 7.1.26, error below 1.5e-7 in erfc) has Phi(-3.35) = 4.0e-4, which the
#   mean divides by, to 1.9e-4 relative: within 8e-5.
# - li20:box: the renormalised box on [-1.25 - 2.7, -1.25 + 1.25] (cut at the bound 0, the far
#   side widened to keep the variance: 2.7 x 1.25 = 3 x 1.125) averages e^x to 0.42148773, its
#   variance 0.07811101 (float32: a few ulp of exponentials below 1; 1e-6 covers them).
# - yb18 composes x^2's Gaussian with exp: the log-normal E = e^(-0.6875) = 0.50283158,
#   V = e^(-0.25) - e^(-1.375) = 0.52596119 (to 1e-6 likewise).
# - The tent and Rules #2 and #3, as docs/rules.md states them (0.3856, 0.4044, 0.4598).
set(yb18_mean 0.50283158+-1e-6)
set(yb18_var 0.52596119+-1e-6)
blc_cli_test(rule_at_default EXIT 0 ARGS eval ${points}/worked_example.glsl --mode bandlimited
  STDIN ${points}/worked_example.txt NUMBERS 0.41920332+-1e-6 0.08439862+-1e-6)
blc_cli_test(rule_at_li20 EXIT 0 ARGS eval ${points}/worked_example.glsl --mode bandlimited
  --rule-at worked_example.glsl:3=li20 STDIN ${points}/worked_example.txt
  NUMBERS 0.4189153+-8e-5 *)
blc_cli_test(rule_at_box EXIT 0 ARGS eval ${points}/worked_example.glsl --mode bandlimited
  --rule-at worked_example.glsl:3=li20:box STDIN ${points}/worked_example.txt
  NUMBERS 0.42148773+-1e-6 0.07811101+-1e-6)
# The renormalised tent on [m - Y3, m + Y4], Y4 = 1.25 to the bound, Y3 Y4 = 6 v (two linear
# pieces falling to 0 at the ends, their masses putting the mean at m), integrated by Simpson's
# rule in double: E = 0.38563403, Var = 0.03907463. Rule #3: e^-1 (1 + (2 m^2 - 1) v) = 1.25 / e.
# Each within the float error of the rules' closed forms, a few ulp of terms below 1.
blc_cli_test(rule_at_tent EXIT 0 ARGS eval ${points}/worked_example.glsl --mode bandlimited
  --rule-at worked_example.glsl:3=li20:tent STDIN ${points}/worked_example.txt
  NUMBERS 0.38563403+-1e-6 0.03907463+-1e-6)
blc_cli_test(rule_at_taylor EXIT 0 ARGS eval ${points}/worked_example.glsl --mode bandlimited
  --rule-at worked_example.glsl:3=li20:taylor STDIN ${points}/worked_example.txt
  NUMBERS 0.45984930+-1e-6 *)
blc_cli_test(rule_at_line EXIT 0 ARGS eval ${points}/worked_example.glsl --mode bandlimited
  --rule-at worked_example.glsl:3=yb18 STDIN ${points}/worked_example.txt NUMBERS ${yb18_mean} ${yb18_var}
  OTHER eval ${points}/worked_example.glsl --mode bandlimited --rules yb18 EQUAL all)
blc_cli_test(rule_at_unused EXIT 0 ARGS eval ${points}/worked_example.glsl --mode bandlimited
  --rule-at worked_example.glsl:9=yb18 STDIN ${points}/worked_example.txt
  STDERR "^worked_example.glsl:9: warning: --rule-at names a line where no instruction varies; it has no effect\n$")
# FILE matches the end of a source path at a '/' (README): 'ample.glsl' is the end of
# 'worked_example.glsl' but not at a '/', and names no file.
blc_cli_test(rule_at_not_at_slash EXIT 0 ARGS eval ${points}/worked_example.glsl --mode bandlimited
  --rule-at ample.glsl:3=yb18 STDIN ${points}/worked_example.txt
  STDERR "^ample.glsl:3: warning: --rule-at names a line where no instruction varies; it has no effect\n$"
  OTHER eval ${points}/worked_example.glsl --mode bandlimited EQUAL all)
blc_cli_test(rule_at_malformed EXIT 1 ARGS compile ${points}/worked_example.glsl --rule-at line3=yb18
  LINES 1 STDERR "option '--rule-at' takes FILE:LINE=SET")
# Per line: lines.glsl has exp(-x^2) of three components of equal moments (lines.txt: m = 1,
# v = 1/4, the worked example) on line 5 and line 6 of lines.glsl and on line 5 of
# lines_lib.glsl, which it includes; results a, b, c, then their variances. A line that --rule-at
# names takes yb18's closed form (above); every other line prints what the run without it prints,
# digit for digit (the same instructions under the same rules). So the set must not reach the
# other lines, nor the other file's line of the same number, nor be ignored.
blc_cli_test(rule_at_one_line EXIT 0 ARGS eval ${points}/lines.glsl --mode bandlimited
  --rule-at lines.glsl:5=yb18 STDIN ${points}/lines.txt NUMBERS ${yb18_mean} * * ${yb18_var} * *
  OTHER eval ${points}/lines.glsl --mode bandlimited EQUAL 1 2 4 5)
blc_cli_test(rule_at_included_file EXIT 0 ARGS eval ${points}/lines.glsl --mode bandlimited
  --rule-at lines_lib.glsl:5=yb18 STDIN ${points}/lines.txt NUMBERS * * ${yb18_mean} * * ${yb18_var}
  OTHER eval ${points}/lines.glsl --mode bandlimited EQUAL 0 1 3 4)
blc_cli_test(rule_at_directory EXIT 0 ARGS eval ${points}/lines.glsl --mode bandlimited
  --rule-at points/lines.glsl:6=yb18 STDIN ${points}/lines.txt NUMBERS * ${yb18_mean} * * ${yb18_var} *
  OTHER eval ${points}/lines.glsl --mode bandlimited EQUAL 0 2 3 5)
# The first --rule-at that matches a line decides (README).
blc_cli_test(rule_at_first_decides EXIT 0 ARGS eval ${points}/lines.glsl --mode bandlimited
  --rule-at lines.glsl:5=yb18 --rule-at points/lines.glsl:5=li20:box STDIN ${points}/lines.txt
  NUMBERS ${yb18_mean} * * ${yb18_var} * * OTHER eval ${points}/lines.glsl --mode bandlimited EQUAL 1 2 4 5)
# Variant files: one line's rules, the whole shader's, and malformed files. The command line's
# --rules replaces the file's "rules", and its --rule-at goes before the file's "at" entries
# (README: "the first entry matching an instruction's line decides, command-line --rule-at
# first"), so a line that both name takes the command line's set.
blc_cli_test(variant_line EXIT 0 ARGS eval ${points}/worked_example.glsl --mode bandlimited
  --variant ${points}/worked_example_yb18.json STDIN ${points}/worked_example.txt NUMBERS ${yb18_mean} ${yb18_var})
blc_cli_test(variant_shader EXIT 0 ARGS eval ${points}/worked_example.glsl --mode bandlimited
  --variant ${points}/all_yb18.json STDIN ${points}/worked_example.txt NUMBERS ${yb18_mean} ${yb18_var})
blc_cli_test(variant_overridden EXIT 0 ARGS eval ${points}/worked_example.glsl --mode bandlimited
  --variant ${points}/all_yb18.json --rules li20:box STDIN ${points}/worked_example.txt
  OTHER eval ${points}/worked_example.glsl --mode bandlimited --rules li20:box EQUAL all)
blc_cli_test(variant_one_line EXIT 0 ARGS eval ${points}/lines.glsl --mode bandlimited
  --variant ${points}/lines_yb18.json STDIN ${points}/lines.txt NUMBERS ${yb18_mean} * * ${yb18_var} * *
  OTHER eval ${points}/lines.glsl --mode bandlimited EQUAL 1 2 4 5)
blc_cli_test(variant_rule_at_first EXIT 0 ARGS eval ${points}/lines.glsl --mode bandlimited
  --variant ${points}/lines_yb18.json --rule-at lines.glsl:5=li20:box STDIN ${points}/lines.txt
  OTHER eval ${points}/lines.glsl --mode bandlimited --rule-at lines.glsl:5=li20:box EQUAL all)
# --rules overrides a variant's "rules", the default set's name included.
blc_cli_test(variant_rules_given EXIT 0 ARGS eval ${points}/lines.glsl --mode bandlimited
  --variant ${points}/all_yb18.json --rules blc STDIN ${points}/lines.txt
  OTHER eval ${points}/lines.glsl --mode bandlimited EQUAL all)
# lines_mixed.json: yb18 for the shader, blc for line 6; --rule-at gives line 5 blc again.
blc_cli_test(variant_rules_and_rule_at EXIT 0 ARGS eval ${points}/lines.glsl --mode bandlimited
  --variant ${points}/lines_mixed.json --rule-at lines.glsl:5=blc STDIN ${points}/lines.txt
  NUMBERS * * ${yb18_mean} * * ${yb18_var} OTHER eval ${points}/lines.glsl --mode bandlimited EQUAL 0 1 3 4)
blc_cli_test(variant_no_line EXIT 1 ARGS compile ${points}/worked_example.glsl --variant ${points}/variant_no_line.json
  LINES 2 STDERR "^tests/cli/points/variant_no_line.json: error: entry 1 of \"at\": it needs \"file\" \\(a string\\), \"line\" \\(from 1\\) and \"rules\"\n")
blc_cli_test(variant_not_json EXIT 1 ARGS compile ${points}/worked_example.glsl --variant ${points}/variant_not_json.json
  LINES 2 STDERR "^tests/cli/points/variant_not_json.json: error: not JSON")
# blc tune (docs/tune.md): its usage errors, and a search on the program whose best assignment is
# known (tests/numeric/tune_test.cpp checks the assignment): both files written, the variant
# readable by compile, with line 6 at the mean.
blc_cli_test(tune_needs_output EXIT 1 ARGS tune tests/tune/known_best.glsl LINES 1
  STDERR "^blc: error: tune needs a file for the chosen variant: -o VARIANT.json")
blc_cli_test(tune_bad_choices EXIT 1 ARGS tune tests/tune/known_best.glsl --choices blc,nope -o ${cli_out}/never.json
  LINES 1 STDERR "^blc: error: option '--choices' takes blc, blc:independent, .* or mean, not 'nope'")
blc_cli_test(tune_bad_budget EXIT 1 ARGS tune tests/tune/known_best.glsl --budget 0.5x -o ${cli_out}/never.json
  LINES 1 STDERR "^blc: error: option '--budget' needs a number from 1 to")
# --from: a start that cannot be read, and one whose rules are not among the choices, at its line.
blc_cli_test(tune_from_missing EXIT 1 ARGS tune tests/tune/known_best.glsl --from ${cli_out}/none.json
  -o ${cli_out}/never.json LINES 2 STDERR "none.json: error: cannot read the variant file"
  ABSENT ${cli_out}/never.json)
blc_cli_test(tune_from_not_a_choice EXIT 1 ARGS tune tests/tune/known_best.glsl --size 64x16 --gt-spp 256
  --from tests/tune/from_dorn.json -o ${cli_out}/never.json LINES 2
  STDERR "known_best.glsl:5: error: --from: the variant takes dorn here, which is not among the choices"
  ABSENT ${cli_out}/never.json)
blc_cli_test(tune_known_best EXIT 0 ARGS tune tests/tune/known_best.glsl --size 64x16 --gt-spp 256
  --target-error 0.1 -o ${cli_out}/tune_known.json
  EXISTS ${cli_out}/tune_known.front.json EXISTS_MATCH "\"blc_front\": 1.*\"chosen\": true"
  STDOUT "\\(3 lines, [0-9]+ variants tried in [0-9]+ s.*\\(chosen\\).*wrote [^\n]*tune_known.json and [^\n]*tune_known.front.json\n$"
  MAKES tuned_variant)
blc_cli_test(tune_variant_compiles EXIT 0 ARGS compile tests/tune/known_best.glsl --variant ${cli_out}/tune_known.json --report
  NEEDS tuned_variant STDOUT "known_best.glsl:6: [^\n]*\n    [^\n]*' of mean \\(")
# A line at the mean that combines band-limited conditions: && takes each probability as its
# likelier value (p > 1/2), so (4, 1) is 1 and (2, 1) is 0 with no variance, and at zero variance
# the original. It used to keep the && on the probabilities, a module that does not validate.
blc_cli_test(mean_line_of_conditions EXIT 0 ARGS eval tests/cli/points/mixed_bool.glsl --mode bandlimited
  --rule-at mixed_bool.glsl:7=mean STDIN tests/cli/points/mixed_bool.txt NUMBERS 1 0 0 0 1 0)
