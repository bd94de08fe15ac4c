// The text of every source line a diagnostic can name, and where each file was included: what
// turns a file and line into the line's text, a token's column and the chain of #includes.
#pragma once

#include "blc/diagnostic.hpp"

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace blc::frontend {

class SourceIndex {
public:
    // The text of `file`, numbered from 1 and as its own #line directives renumber it (the
    // user's file; each file it includes). A file added twice keeps its first text.
    void addFile(const std::string& text, const std::string& file);
    // `file` was included by `includer`, written as `header` (glslang does not say at which
    // line: includeChain finds the directive in the includer's text).
    void addInclude(const std::string& file, const std::string& includer,
                    const std::string& header);

    // The column (from 1) where `token` first stands on the line as a whole word, 0 if nowhere;
    // of alternatives "a|b", the first that the line holds.
    unsigned column(const std::string& file, unsigned line, const std::string& token) const;
    // Completes a diagnostic at a known line: its text, and its column from its token.
    void locate(Diagnostic& d) const;
    // A note at each #include that led to `file`, innermost first, as C compilers give them.
    std::vector<Diagnostic> includeChain(const std::string& file) const;

    // `next` with every diagnostic located, and an error or warning in an included file followed
    // by its include chain. It refers to this index, which must outlive it.
    DiagnosticConsumer locating(const DiagnosticConsumer& next) const;

private:
    struct Include {
        std::string includer;
        std::string header;
    };
    const std::string* text(const std::string& file, unsigned line) const;
    // The line of `file` whose #include names `header`, 0 if none.
    unsigned includeLine(const std::string& file, const std::string& header) const;
    void index() const;

    std::vector<std::pair<std::string, std::string>> texts_;  // (text, its file's name)
    std::set<std::string> files_;
    std::map<std::string, Include> includes_;  // by the included file's name
    mutable std::size_t indexed_ = 0;
    mutable std::map<std::pair<std::string, unsigned>, std::string> lines_;
};

}  // namespace blc::frontend
