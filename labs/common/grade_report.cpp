#include "grade_report.hpp"

#include <nlohmann/json.hpp>

namespace tessera::lab {
namespace {

using nlohmann::json;

std::string mistakes_text(const GradeReport& r) {
    std::string out;
    for (const MistakeFound& m : r.mistakes)
        out += "likely mistake: " + m.description + " [mistake: " + m.id + "]\n  " + m.evidence + "\n";
    return out;
}

std::string summary(const GradeReport& r) {
    std::string s = r.lab + ": " + r.title + "\n";
    if (!r.finished) s += "the grader stopped before its last check (a crash or a time-out): checks that did not run earn 0\n";
    return s + mistakes_text(r);
}

json tessera_json(const GradeReport& r) {
    json tests = json::array(), mistakes = json::array();
    for (const CheckResult& c : r.checks)
        tests.push_back({{"number", c.number}, {"name", c.name}, {"score", c.earned}, {"max_score", c.points},
                         {"status", c.output.empty() ? "passed" : "failed"}, {"output", c.output}});
    for (const MistakeFound& m : r.mistakes) mistakes.push_back({{"id", m.id}, {"description", m.description}, {"evidence", m.evidence}});
    return {{"lab", r.lab}, {"title", r.title}, {"score", earned_points(r)}, {"max_score", possible_points(r)},
            {"finished", r.finished}, {"execution_time", r.seconds}, {"tests", tests}, {"mistakes", mistakes}};
}

// Gradescope autograder specification, "Output format".
json gradescope(const GradeReport& r) {
    json tests = json::array();
    for (const CheckResult& c : r.checks)
        tests.push_back({{"name", c.name}, {"number", c.number}, {"score", c.earned}, {"max_score", c.points},
                         {"status", c.output.empty() ? "passed" : "failed"}, {"output", c.output}, {"visibility", "visible"}});
    return {{"score", earned_points(r)}, {"execution_time", r.seconds}, {"output", summary(r)},
            {"output_format", "text"}, {"visibility", "visible"}, {"stdout_visibility", "hidden"}, {"tests", tests}};
}

// education/autograding-command-grader's `result` before base64, with one test per check, so
// the grading reporter's sum of tests[].score gives partial credit.
json github(const GradeReport& r) {
    json tests = json::array();
    bool all = r.finished;
    for (const CheckResult& c : r.checks) {
        all = all && c.output.empty();
        tests.push_back({{"name", c.number + " " + c.name}, {"status", c.output.empty() ? "pass" : "fail"}, {"score", c.earned},
                         {"message", c.output}, {"test_code", "scripts/lab.sh grade " + r.lab}, {"filename", ""}, {"line_no", 0},
                         {"duration", 0}});
    }
    return {{"version", 1}, {"status", r.finished ? (all ? "pass" : "fail") : "error"}, {"max_score", possible_points(r)},
            {"tests", tests}};
}

// PrairieLearn, "Externally graded questions": score in [0, 1].
json prairielearn(const GradeReport& r) {
    json tests = json::array();
    for (const CheckResult& c : r.checks)
        tests.push_back({{"name", c.number + " " + c.name}, {"points", c.earned}, {"max_points", c.points}, {"message", c.output}});
    const int max = possible_points(r);
    return {{"gradable", true}, {"score", max > 0 ? static_cast<double>(earned_points(r)) / max : 0.0},
            {"message", summary(r)}, {"tests", tests}};
}

}  // namespace

int earned_points(const GradeReport& r) {
    int sum = 0;
    for (const CheckResult& c : r.checks) sum += c.earned;
    return sum;
}

int possible_points(const GradeReport& r) {
    int sum = 0;
    for (const CheckResult& c : r.checks) sum += c.points;
    return sum;
}

bool is_report_format(const std::string& f) {
    return f == "text" || f == "json" || f == "gradescope" || f == "github" || f == "prairielearn";
}

std::string render_report(const GradeReport& r, const std::string& format) {
    const json j = format == "gradescope" ? gradescope(r) : format == "github" ? github(r)
                   : format == "prairielearn" ? prairielearn(r) : tessera_json(r);
    return j.dump(2) + "\n";
}

}  // namespace tessera::lab
