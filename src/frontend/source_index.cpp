#include "frontend/source_index.hpp"

#include <cctype>
#include <regex>
#include <sstream>

namespace blc::frontend {

void SourceIndex::addFile(const std::string& text, const std::string& file) {
    if (files_.insert(file).second) texts_.emplace_back(text, file);
}

void SourceIndex::addInclude(const std::string& file, const std::string& includer,
                             const std::string& header) {
    includes_.emplace(file, Include{includer, header});
}

// Indexed on the first question, so a compile without a diagnostic pays nothing.
void SourceIndex::index() const {
    static const std::regex directive(R"re(^\s*#\s*line\s+(\d+)(?:\s+"((?:[^"\\]|\\.)*)")?)re");
    for (; indexed_ < texts_.size(); ++indexed_) {
        std::string file = texts_[indexed_].second;
        std::istringstream in(texts_[indexed_].first);
        std::string line;
        unsigned number = 1;
        std::smatch m;
        while (std::getline(in, line)) {
            if (!line.empty() && line.back() == '\r') line.pop_back();
            if (line.find('#') != std::string::npos && std::regex_search(line, m, directive)) {
                number = static_cast<unsigned>(std::stoul(m[1].str().substr(0, 9)));
                if (m[2].matched)
                    file = std::regex_replace(m[2].str(), std::regex(R"(\\(.))"), "$1");
                continue;
            }
            lines_.emplace(std::make_pair(file, number++), line);
        }
    }
}

const std::string* SourceIndex::text(const std::string& file, unsigned line) const {
    index();
    const auto found = lines_.find({file, line});
    return found == lines_.end() ? nullptr : &found->second;
}

unsigned SourceIndex::includeLine(const std::string& file, const std::string& header) const {
    static const std::regex directive(R"(^\s*#\s*include\s*["<]([^">]*)[">])");
    index();
    std::smatch m;
    for (auto l = lines_.lower_bound({file, 0}); l != lines_.end() && l->first.first == file; ++l)
        if (std::regex_search(l->second, m, directive) && m[1].str() == header)
            return l->first.second;
    return 0;
}

unsigned SourceIndex::column(const std::string& file, unsigned line,
                             const std::string& token) const {
    if (const std::size_t bar = token.find('|'); bar != std::string::npos && bar > 0) {
        const unsigned first = column(file, line, token.substr(0, bar));
        return first != 0 ? first : column(file, line, token.substr(bar + 1));
    }
    const std::string* t = text(file, line);
    if (t == nullptr || token.empty()) return 0;
    auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
    for (std::size_t at = t->find(token); at != std::string::npos; at = t->find(token, at + 1)) {
        const bool starts = at == 0 || !word((*t)[at - 1]) || !word(token.front());
        const std::size_t end = at + token.size();
        const bool ends = end == t->size() || !word((*t)[end]) || !word(token.back());
        if (starts && ends) return static_cast<unsigned>(at + 1);
    }
    return 0;
}

void SourceIndex::locate(Diagnostic& d) const {
    if (d.file.empty() || d.line == 0) return;
    if (d.column == 0) d.column = column(d.file, d.line, d.token);
    if (const std::string* t = text(d.file, d.line); t != nullptr && d.sourceLine.empty())
        d.sourceLine = *t;
}

std::vector<Diagnostic> SourceIndex::includeChain(const std::string& file) const {
    std::vector<Diagnostic> notes;
    std::string at = file;
    for (unsigned depth = 0; depth < 64; ++depth) {
        const auto site = includes_.find(at);
        if (site == includes_.end()) break;
        Diagnostic note{Severity::Note, site->second.includer,
                        includeLine(site->second.includer, site->second.header), 0,
                        "'" + site->second.header + "' is included here"};
        note.token = site->second.header;
        locate(note);
        notes.push_back(std::move(note));
        at = site->second.includer;
    }
    return notes;
}

DiagnosticConsumer SourceIndex::locating(const DiagnosticConsumer& next) const {
    return [this, next](const Diagnostic& given) {
        Diagnostic d = given;
        locate(d);
        next(d);
        if (d.severity != Severity::Note)
            for (const Diagnostic& note : includeChain(d.file)) next(note);
    };
}

}  // namespace blc::frontend
