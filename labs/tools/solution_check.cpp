// solution_check: does a directory (a student kit) hold any lab's solution, in any form?
//
//   solution_check LABS_TXT SOLUTION_ROOT KIT_DIR
//
// For each lab of labs.txt, the solution's distinctive statements are what its statements
// compute (the token sequence after an assignment or `return`, comments and layout dropped),
// where that is at least kMinTokens - 2 tokens with an operator in it and the starter does not
// give it. Every source and text file under KIT_DIR is
// tokenised the same way, and any distinctive statement found there is reported with its file.
// Exit status: 0 when the kit holds none, 1 when it holds some, 2 on bad input. A check by
// content, not by file name: a copy of the answer pasted into another file, transcribed into a
// "fast path" or quoted in a handout is found wherever it is.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMinTokens = 8;

std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// C++ tokens: identifiers and numbers, string and character literals, and punctuation one
// character at a time (so `a+=b` and `a += b` tokenise alike). Comments and preprocessor
// lines are dropped.
std::vector<std::string> tokens(const std::string& text) {
    std::vector<std::string> out;
    std::size_t i = 0;
    const std::size_t n = text.size();
    bool line_start = true;
    while (i < n) {
        const char c = text[i];
        if (c == '\n') { line_start = true; ++i; continue; }
        if (c == ' ' || c == '\t' || c == '\r') { ++i; continue; }
        if (line_start && c == '#') {  // a preprocessor line (and its continuations)
            while (i < n && text[i] != '\n') i += text[i] == '\\' && i + 1 < n ? 2 : 1;
            continue;
        }
        line_start = false;
        if (c == '/' && i + 1 < n && text[i + 1] == '/') { while (i < n && text[i] != '\n') ++i; continue; }
        if (c == '/' && i + 1 < n && text[i + 1] == '*') {
            const std::size_t end = text.find("*/", i + 2);
            i = end == std::string::npos ? n : end + 2;
            continue;
        }
        if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' ) {
            std::size_t j = i;
            while (j < n && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_' ||
                             (text[j] == '.' && j + 1 < n && std::isdigit(static_cast<unsigned char>(text[j + 1]))) ||
                             (std::isdigit(static_cast<unsigned char>(text[i])) && (text[j] == '.' || ((text[j] == '+' || text[j] == '-') && (text[j - 1] == 'e' || text[j - 1] == 'E'))))))
                ++j;
            if (j == i) j = i + 1;  // a lone '.'
            out.emplace_back(text.substr(i, j - i));
            i = j;
            continue;
        }
        if (c == '"' || c == '\'') {
            std::size_t j = i + 1;
            while (j < n && text[j] != c) j += text[j] == '\\' ? 2 : 1;
            out.emplace_back(text.substr(i, std::min(j + 1, n) - i));
            i = j + 1;
            continue;
        }
        out.emplace_back(1, c);
        ++i;
    }
    return out;
}

std::vector<std::vector<std::string>> statements(const std::vector<std::string>& t) {
    std::vector<std::vector<std::string>> out(1);
    for (const std::string& tok : t) {
        if (tok == ";" || tok == "{" || tok == "}") {
            if (!out.back().empty()) out.emplace_back();
            continue;
        }
        out.back().push_back(tok);
    }
    if (out.back().empty()) out.pop_back();
    return out;
}

std::string joined(const std::vector<std::string>& s) {
    std::string r;
    for (const std::string& t : s) r += (r.empty() ? "" : " ") + t;
    return r;
}

// What a statement computes: the tokens after its (first) assignment or `return`, where that
// leaves enough to be distinctive, else the whole statement. So `bool top = <rule>;` in one
// file and `return <rule>;` in another are the same answer.
std::vector<std::string> core(const std::vector<std::string>& s) {
    static const std::string ops = "<>!=+-*/%&|^";
    for (std::size_t i = 0; i < s.size(); ++i) {
        const bool assign = s[i] == "=" && (i == 0 || ops.find(s[i - 1]) == std::string::npos) && (i + 1 == s.size() || s[i + 1] != "=");
        if (assign || s[i] == "return") {
            std::vector<std::string> rest(s.begin() + static_cast<std::ptrdiff_t>(i) + 1, s.end());
            return rest.size() >= kMinTokens - 2 ? rest : s;
        }
    }
    return s;
}

// Whether a statement computes something: an arithmetic or comparison operator in it.
bool computes(const std::vector<std::string>& s) {
    for (const std::string& t : s)
        if (t == "+" || t == "-" || t == "*" || t == "/" || t == "%" || t == "<" || t == ">" || t == "?") return true;
    return false;
}

bool scanned(const fs::path& p) {
    static const std::set<std::string> kinds = {".cpp", ".hpp", ".h", ".cc", ".inl", ".md", ".txt", ".py", ".sh", ".cmake", ".json", ".html"};
    return kinds.count(p.extension().string()) > 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 4) {
        std::cerr << "usage: solution_check LABS_TXT SOLUTION_ROOT KIT_DIR\n";
        return 2;
    }
    const fs::path labs_txt = argv[1], root = argv[2], kit = argv[3];
    std::ifstream list(labs_txt);
    if (!list) {
        std::cerr << "solution_check: cannot read " << labs_txt << "\n";
        return 2;
    }
    // Every distinctive statement, with the lab it gives away.
    std::map<std::string, std::string> distinctive;
    std::map<std::string, int> per_lab;
    std::string line;
    while (std::getline(list, line)) {
        std::istringstream fields(line);
        std::string lab, real;
        if (!(fields >> lab >> real) || lab.rfind("lab", 0) != 0) continue;
        const fs::path solution = root / real, starter = root / "labs" / lab / fs::path(real).filename();
        if (!fs::exists(solution) || !fs::exists(starter)) {
            std::cerr << "solution_check: " << lab << ": no " << (fs::exists(solution) ? starter : solution) << "\n";
            return 2;
        }
        std::set<std::string> given;
        const std::string starter_text = " " + joined(tokens(read(starter))) + " ";
        for (const auto& s : statements(tokens(read(solution)))) {
            const std::vector<std::string> c = core(s);
            if (c.size() < kMinTokens - 2 || !computes(c)) continue;
            const std::string key = joined(c);
            if (starter_text.find(" " + key + " ") != std::string::npos) continue;  // given in the starter
            distinctive.emplace(key, lab);
        }
        per_lab[lab] = 0;
        for (const auto& [k, l] : distinctive) per_lab[lab] += l == lab;
    }
    std::map<std::string, int> found_per_lab;
    std::size_t hits = 0, files = 0;
    for (const auto& entry : fs::recursive_directory_iterator(kit, fs::directory_options::skip_permission_denied)) {
        if (!entry.is_regular_file() || !scanned(entry.path())) continue;
        const std::string rel = fs::relative(entry.path(), kit).string();
        if (rel.rfind("build", 0) == 0 || rel.rfind("out/", 0) == 0) continue;  // the kit's own build products
        ++files;
        // The file as one token sequence: a statement is found anywhere inside it.
        const std::string text = " " + joined(tokens(read(entry.path()))) + " ";
        for (const auto& [key, lab] : distinctive)
            if (text.find(" " + key + " ") != std::string::npos) {
                ++found_per_lab[lab];
                if (++hits <= 40) std::cout << rel << ": holds a statement of " << lab << "'s solution: " << key << "\n";
            }
    }
    std::cout << "solution_check: " << distinctive.size() << " distinctive statements (";
    bool first = true;
    for (const auto& [lab, n] : per_lab) std::cout << (first ? "" : ", ") << lab << " " << n, first = false;
    std::cout << ") searched in " << files << " files of " << kit.string() << ": " << hits << " found";
    for (const auto& [lab, n] : found_per_lab) std::cout << (n ? " " + lab + ":" + std::to_string(n) : "");
    std::cout << "\n";
    return hits == 0 ? 0 : 1;
}
