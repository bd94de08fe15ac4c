// Source positions in messages: lines through #line, a token's column, the include chain, and
// the caret drawn under a column.
#include "frontend/source_index.hpp"

#include <catch2/catch.hpp>

using blc::Diagnostic;
using blc::Severity;
using blc::frontend::SourceIndex;

TEST_CASE("a diagnostic is completed with its line's text and its token's column", "[diagnostic]") {
    SourceIndex sources;
    sources.addFile("float f(float x) {\n\treturn x ^ 3;\n}\n#line 10\nfloat g = sinh(1.0);\n",
                    "a.glsl");
    Diagnostic d{Severity::Error, "a.glsl", 2, 0, "no rule"};
    d.token = "^";
    sources.locate(d);
    CHECK(d.column == 11);
    CHECK(d.sourceLine == "\treturn x ^ 3;");
    // The tab before the column stays a tab, so the caret lines up however tabs expand.
    CHECK(blc::excerpt(d) == "    \treturn x ^ 3;\n    \t         ^\n");

    Diagnostic renumbered{Severity::Error, "a.glsl", 10, 0, "no rule"};
    renumbered.token = "sinh(";
    sources.locate(renumbered);
    CHECK(renumbered.column == 11);
    CHECK(renumbered.sourceLine == "float g = sinh(1.0);");

    // A token is found as a whole word only: "loat" is not in "float".
    CHECK(sources.column("a.glsl", 1, "loat") == 0);
    CHECK(sources.column("a.glsl", 1, "x") == 15);
    // Of alternatives, the first that the line holds (a lone '|' is the operator itself).
    CHECK(sources.column("a.glsl", 2, "for|while|return") == 2);
    // A line the file does not have: no text, no caret.
    Diagnostic past{Severity::Error, "a.glsl", 99, 0, "no rule"};
    sources.locate(past);
    CHECK(past.sourceLine.empty());
    CHECK(blc::excerpt(past).empty());
}

TEST_CASE("an error in an included file is followed by the chain of includes", "[diagnostic]") {
    SourceIndex sources;
    sources.addFile("#include \"mid.glsl\"\nfloat shade(vec2 p) { return f(p.x); }\n", "main.glsl");
    sources.addFile("\n#include \"leaf.glsl\"\n", "mid.glsl");
    sources.addFile("float f(float x) { return x; }\n", "leaf.glsl");
    sources.addInclude("mid.glsl", "main.glsl", "mid.glsl");
    sources.addInclude("leaf.glsl", "mid.glsl", "leaf.glsl");
    std::vector<Diagnostic> seen;
    const auto sink = sources.locating([&](const Diagnostic& d) { seen.push_back(d); });
    sink({Severity::Error, "leaf.glsl", 1, 0, "bad"});
    REQUIRE(seen.size() == 3);
    CHECK(blc::format(seen[0]) == "leaf.glsl:1: error: bad");
    CHECK(blc::format(seen[1]) == "mid.glsl:2:11: note: 'leaf.glsl' is included here");
    CHECK(blc::format(seen[2]) == "main.glsl:1:11: note: 'mid.glsl' is included here");
    CHECK(seen[2].sourceLine == "#include \"mid.glsl\"");
}
