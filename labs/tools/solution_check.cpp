// solution_check: does a directory (a student kit) hold any lab's solution, in any form? Do
// the starters' TODOs state contracts, or the code that fulfils them?
//
//   solution_check LABS_TXT SOLUTION_ROOT KIT_DIR
//   solution_check --starters LABS_TXT SOLUTION_ROOT
//
// For each lab of labs.txt, the solution's distinctive statements are what its statements
// compute (the token sequence after an assignment or `return`, comments and layout dropped),
// where that is at least kMinTokens - 2 tokens with an operator in it and the starter's code
// does not give it (a given helper is not an answer). Multiplication signs are dropped on both
// sides, so a handout's "(b.x - a.x)(p.y - a.y)" is the same answer as the code's
// "(b.x - a.x) * (p.y - a.y)".
//
// KIT_DIR: every source and text file under it is tokenised the same way, and any distinctive
// statement found there is reported with its file. A check by content, not by file name: a
// copy of the answer pasted into another file, transcribed into a "fast path" or quoted in a
// handout is found wherever it is.
//
// --starters: each starter's comments (its TODOs) are tokenised as code, and any of its own
// lab's distinctive statements found there is reported: a TODO says what to compute and which
// rule applies, never the expression (issue 20).
//
// Exit status: 0 when none is found, 1 when some are, 2 on bad input.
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
        // Prose writes a product as U+00B7 (middle dot) or U+00D7 (times): both are '*'.
        const unsigned char u = static_cast<unsigned char>(c), next = i + 1 < n ? static_cast<unsigned char>(text[i + 1]) : 0;
        if ((u == 0xC2 && next == 0xB7) || (u == 0xC3 && next == 0x97)) {
            out.emplace_back("*");
            i += 2;
            continue;
        }
        out.emplace_back(1, c);
        ++i;
    }
    return out;
}

// The text of a source file's comments, one comment per line, so that tokens() reads what a
// TODO says as it would read code. (String literals are skipped, so "//" in one is no comment.)
std::string comments(const std::string& text) {
    std::string out;
    std::size_t i = 0;
    const std::size_t n = text.size();
    while (i < n) {
        const char c = text[i];
        if (c == '"' || c == '\'') {
            std::size_t j = i + 1;
            while (j < n && text[j] != c && text[j] != '\n') j += text[j] == '\\' ? 2 : 1;
            i = j + 1;
        } else if (c == '/' && i + 1 < n && text[i + 1] == '/') {
            const std::size_t end = std::min(text.find('\n', i), n);
            out.append(text, i + 2, end - i - 2).push_back('\n');
            i = end;
        } else if (c == '/' && i + 1 < n && text[i + 1] == '*') {
            const std::size_t end = std::min(text.find("*/", i + 2), n);
            out.append(text, i + 2, end - i - 2).push_back('\n');
            i = end + 2;
        } else {
            ++i;
        }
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


// A token sequence as one string to search in, with the multiplication signs left out: prose
// often writes a product without one.
std::string searchable(const std::vector<std::string>& t) {
    std::string r = " ";
    for (const std::string& tok : t)
        if (tok != "*") r += tok + " ";
    return r;
}

struct Lab {
    std::string name;
    fs::path solution, starter;
};

// Every distinctive statement (as searchable() writes it), with the lab it gives away.
std::map<std::string, std::string> distinctive_statements(const std::vector<Lab>& labs, std::map<std::string, int>& per_lab) {
    std::map<std::string, std::string> distinctive;
    for (const Lab& lab : labs) {
        const std::string starter_code = searchable(tokens(read(lab.starter)));
        per_lab[lab.name] = 0;
        for (const auto& s : statements(tokens(read(lab.solution)))) {
            const std::vector<std::string> c = core(s);
            if (c.size() < kMinTokens - 2 || !computes(c)) continue;
            const std::string key = searchable(c);
            if (starter_code.find(key) != std::string::npos) continue;  // given in the starter
            if (distinctive.emplace(key, lab.name).second) ++per_lab[lab.name];
        }
    }
    return distinctive;
}

void print_summary(const std::map<std::string, std::string>& distinctive, const std::map<std::string, int>& per_lab) {
    std::cout << "solution_check: " << distinctive.size() << " distinctive statements (";
    bool first = true;
    for (const auto& [lab, n] : per_lab) std::cout << (first ? "" : ", ") << lab << " " << n, first = false;
    std::cout << ")";
}

std::string trimmed(const std::string& key) { return key.size() > 2 ? key.substr(1, key.size() - 2) : key; }

// The kit: no file under it holds any lab's distinctive statement.
int check_kit(const std::map<std::string, std::string>& distinctive, const std::map<std::string, int>& per_lab, const fs::path& kit) {
    std::map<std::string, int> found_per_lab;
    std::size_t hits = 0, files = 0;
    for (const auto& entry : fs::recursive_directory_iterator(kit, fs::directory_options::skip_permission_denied)) {
        if (!entry.is_regular_file() || !scanned(entry.path())) continue;
        const std::string rel = fs::relative(entry.path(), kit).string();
        if (rel.rfind("build", 0) == 0 || rel.rfind("out/", 0) == 0) continue;  // the kit's own build products
        ++files;
        // The file as one token sequence: a statement is found anywhere inside it.
        const std::string text = searchable(tokens(read(entry.path())));
        for (const auto& [key, lab] : distinctive)
            if (text.find(key) != std::string::npos) {
                ++found_per_lab[lab];
                if (++hits <= 40) std::cout << rel << ": holds a statement of " << lab << "'s solution: " << trimmed(key) << "\n";
            }
    }
    print_summary(distinctive, per_lab);
    std::cout << " searched in " << files << " files of " << kit.string() << ": " << hits << " found";
    for (const auto& [lab, n] : found_per_lab) std::cout << (n ? " " + lab + ":" + std::to_string(n) : "");
    std::cout << "\n";
    return hits == 0 ? 0 : 1;
}

// The starters: no TODO (no comment) of a starter spells out its own lab's answer.
int check_starters(const std::map<std::string, std::string>& distinctive, const std::map<std::string, int>& per_lab,
                   const std::vector<Lab>& labs, const fs::path& root) {
    std::size_t hits = 0;
    for (const Lab& lab : labs) {
        const std::string said = searchable(tokens(comments(read(lab.starter))));
        for (const auto& [key, owner] : distinctive)
            if (owner == lab.name && said.find(key) != std::string::npos && ++hits <= 40)
                std::cout << fs::relative(lab.starter, root).string() << ": a comment spells out the solution's statement: "
                          << trimmed(key) << "\n";
    }
    print_summary(distinctive, per_lab);
    std::cout << " searched in the comments of " << labs.size() << " starters: " << hits << " found\n";
    return hits == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
    const bool starters = argc == 4 && std::string(argv[1]) == "--starters";
    if (argc != 4) {
        std::cerr << "usage: solution_check LABS_TXT SOLUTION_ROOT KIT_DIR\n"
                     "       solution_check --starters LABS_TXT SOLUTION_ROOT\n";
        return 2;
    }
    const fs::path labs_txt = argv[starters ? 2 : 1], root = argv[starters ? 3 : 2];
    std::ifstream list(labs_txt);
    if (!list) {
        std::cerr << "solution_check: cannot read " << labs_txt << "\n";
        return 2;
    }
    std::vector<Lab> labs;
    std::string line;
    while (std::getline(list, line)) {
        std::istringstream fields(line);
        std::string name, real;
        if (!(fields >> name >> real) || name.rfind("lab", 0) != 0) continue;
        Lab lab{name, root / real, root / "labs" / name / fs::path(real).filename()};
        if (!fs::exists(lab.solution) || !fs::exists(lab.starter)) {
            std::cerr << "solution_check: " << name << ": no " << (fs::exists(lab.solution) ? lab.starter : lab.solution) << "\n";
            return 2;
        }
        labs.push_back(lab);
    }
    std::map<std::string, int> per_lab;
    const std::map<std::string, std::string> distinctive = distinctive_statements(labs, per_lab);
    return starters ? check_starters(distinctive, per_lab, labs, root) : check_kit(distinctive, per_lab, argv[3]);
}
