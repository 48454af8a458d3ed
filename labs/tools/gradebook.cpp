// The gradebook of a batch (scripts/lab.sh grade-all): one row per student with the points of
// every check, the total and the reason for anything that did not run. The columns come from
// the reference solution's results (every check, in order); a student's results.json (--format
// json) may hold fewer checks (a crash or a time-out stops the grader) or none (the file did
// not compile): what did not run earns 0, and the reason column says why.
//   tessera_gradebook REFERENCE_RESULTS OUT.csv [STUDENT RESULTS_JSON REASON]...
//   tessera_gradebook --list RESULTS      "number<TAB>points<TAB>name" per check (lab.sh classroom)
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

using nlohmann::json;

namespace {

json read_json(const std::string& path) {
    std::ifstream in(path);
    if (!in) return nullptr;
    return json::parse(in, nullptr, false);
}

// RFC 4180: quote every field that holds a comma, a quote or a line break.
std::string csv(const std::string& s) {
    if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
    std::string out = "\"";
    for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

}  // namespace

int main(int argc, char** argv) {
    if (argc == 3 && std::string(argv[1]) == "--list") {
        const json r = read_json(argv[2]);
        if (!r.is_object() || !r.contains("tests")) return 2;
        for (const json& t : r["tests"])
            std::printf("%s\t%d\t%s\n", t["number"].get<std::string>().c_str(), t["max_score"].get<int>(), t["name"].get<std::string>().c_str());
        return 0;
    }
    if (argc < 3 || (argc - 3) % 3 != 0) {
        std::fprintf(stderr, "usage: tessera_gradebook REFERENCE_RESULTS OUT.csv [STUDENT RESULTS_JSON REASON]...\n");
        return 2;
    }
    const json reference = read_json(argv[1]);
    if (!reference.is_object() || !reference.contains("tests")) {
        std::fprintf(stderr, "tessera_gradebook: %s is not a grader's --format json results\n", argv[1]);
        return 2;
    }
    std::ofstream out(argv[2]);
    out << "student";
    int max_total = 0;
    for (const json& t : reference["tests"]) {
        out << ',' << csv(t["number"].get<std::string>() + " " + t["name"].get<std::string>() + " (" +
                          std::to_string(t["max_score"].get<int>()) + ")");
        max_total += t["max_score"].get<int>();
    }
    out << ",total,max,reason\n";
    for (int i = 3; i + 2 < argc; i += 3) {
        const json r = read_json(argv[i + 1]);
        std::map<std::string, int> earned;
        std::string reason = argv[i + 2];
        try {
            if (r.is_object() && r.contains("tests")) {
                for (const json& t : r["tests"]) earned[t.at("number").get<std::string>()] = t.at("score").get<int>();
                if (reason.empty() && !r.value("finished", false)) reason = "the grader stopped before its last check";
            } else if (reason.empty()) {
                reason = "no results";
            }
        } catch (const json::exception&) {
            earned.clear();
            if (reason.empty()) reason = "its results file is not the grader's";
        }
        int total = 0;
        out << csv(argv[i]);
        for (const json& t : reference["tests"]) {
            const auto it = earned.find(t["number"].get<std::string>());
            const int max = t["max_score"].get<int>();
            const int points = it == earned.end() ? 0 : std::max(0, std::min(it->second, max));
            total += points;
            out << ',' << points;
        }
        out << ',' << total << ',' << max_total << ',' << csv(reason) << '\n';
    }
    return out ? 0 : 1;
}
