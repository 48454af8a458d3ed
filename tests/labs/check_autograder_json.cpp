// Validates a grader's --format output against what each platform documents (docs in
// labs/README.md; the fields as ../shared/docs/course-tools.md quotes them):
//   gradescope    Gradescope's autograder specification, "Output format": top-level score,
//                 execution_time, output, output_format, visibility, stdout_visibility, tests[]
//                 with name, number, score, max_score, status (passed|failed), output,
//                 visibility; no other fields; score = the sum of the tests' scores.
//   github        education/autograding-command-grader's result: version 1, status
//                 pass|fail|error, max_score, tests[] with name, status, score, message,
//                 test_code, filename, line_no, duration.
//   prairielearn  PrairieLearn's external grader: gradable, score in [0, 1], message, tests[]
//                 with name, points, max_points, message.
//   json          Tessera's: lab, title, score, max_score, finished, tests[], mistakes[].
// Also checks the scores against EXPECT_SCORE/EXPECT_MAX when given.
//   check_autograder_json FORMAT FILE [EXPECT_SCORE EXPECT_MAX]
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

using nlohmann::json;

namespace {

int failures = 0;
void fail(const std::string& what) {
    std::printf("FAIL: %s\n", what.c_str());
    ++failures;
}

void only(const json& o, const std::set<std::string>& allowed, const std::string& where) {
    for (auto it = o.begin(); it != o.end(); ++it)
        if (!allowed.count(it.key())) fail(where + ": field '" + it.key() + "' is not in the specification");
}

void need(const json& o, const std::string& key, bool (json::*is)() const, const std::string& where) {
    if (!o.contains(key)) fail(where + ": '" + key + "' is missing");
    else if (!(o[key].*is)()) fail(where + ": '" + key + "' has the wrong type: " + o[key].dump());
}

void one_of(const json& o, const std::string& key, const std::set<std::string>& values, const std::string& where) {
    if (o.contains(key) && (!o[key].is_string() || !values.count(o[key].get<std::string>())))
        fail(where + ": '" + key + "' = " + o[key].dump() + " is not an allowed value");
}

const std::set<std::string> kVisibility = {"hidden", "after_due_date", "after_published", "visible"};
const std::set<std::string> kTextFormat = {"text", "html", "simple_format", "md", "ansi"};

double gradescope(const json& r, double& max) {
    only(r, {"score", "execution_time", "output", "output_format", "test_output_format", "test_name_format", "visibility",
             "stdout_visibility", "extra_data", "tests", "leaderboard"},
         "results");
    need(r, "score", &json::is_number, "results");
    need(r, "tests", &json::is_array, "results");
    one_of(r, "visibility", kVisibility, "results");
    one_of(r, "stdout_visibility", kVisibility, "results");
    one_of(r, "output_format", kTextFormat, "results");
    double sum = 0;
    for (std::size_t i = 0; i < r["tests"].size(); ++i) {
        const json& t = r["tests"][i];
        const std::string w = "tests[" + std::to_string(i) + "]";
        only(t, {"score", "max_score", "status", "name", "name_format", "number", "output", "output_format", "tags",
                 "visibility", "extra_data"},
             w);
        need(t, "name", &json::is_string, w);
        need(t, "score", &json::is_number, w);
        need(t, "max_score", &json::is_number, w);
        need(t, "number", &json::is_string, w);
        one_of(t, "status", {"passed", "failed"}, w);
        one_of(t, "visibility", kVisibility, w);
        if (t.contains("score") && t.contains("max_score") && t["score"].is_number() && t["max_score"].is_number()) {
            sum += t["score"].get<double>();
            max += t["max_score"].get<double>();
            if (t["score"].get<double>() > t["max_score"].get<double>()) fail(w + ": score above max_score");
        }
    }
    if (r["score"].is_number() && r["score"].get<double>() != sum) fail("results: score is not the sum of the tests' scores");
    return r.value("score", 0.0);
}

double github(const json& r, double& max) {
    only(r, {"version", "status", "max_score", "tests"}, "result");
    if (r.value("version", 0) != 1) fail("result: version must be 1");
    one_of(r, "status", {"pass", "fail", "error"}, "result");
    need(r, "max_score", &json::is_number, "result");
    need(r, "tests", &json::is_array, "result");
    double sum = 0;
    for (std::size_t i = 0; i < r["tests"].size(); ++i) {
        const json& t = r["tests"][i];
        const std::string w = "tests[" + std::to_string(i) + "]";
        only(t, {"name", "status", "score", "message", "test_code", "filename", "line_no", "duration"}, w);
        need(t, "name", &json::is_string, w);
        need(t, "score", &json::is_number, w);
        need(t, "message", &json::is_string, w);
        need(t, "line_no", &json::is_number_integer, w);
        one_of(t, "status", {"pass", "fail", "error"}, w);
        sum += t.value("score", 0.0);
    }
    max = r.value("max_score", 0.0);
    return sum;
}

double prairielearn(const json& r, double& max) {
    need(r, "gradable", &json::is_boolean, "results");
    need(r, "score", &json::is_number, "results");
    need(r, "tests", &json::is_array, "results");
    const double score = r.value("score", -1.0);
    if (!(score >= 0.0 && score <= 1.0)) fail("results: score must be in [0, 1]");
    double points = 0;
    for (std::size_t i = 0; i < r["tests"].size(); ++i) {
        const json& t = r["tests"][i];
        const std::string w = "tests[" + std::to_string(i) + "]";
        need(t, "name", &json::is_string, w);
        need(t, "points", &json::is_number, w);
        need(t, "max_points", &json::is_number, w);
        points += t.value("points", 0.0);
        max += t.value("max_points", 0.0);
    }
    if (max > 0 && std::abs(points / max - score) > 1e-9) fail("results: score is not points / max_points");
    return points;
}

double tessera(const json& r, double& max) {
    only(r, {"lab", "title", "score", "max_score", "finished", "execution_time", "tests", "mistakes"}, "results");
    need(r, "tests", &json::is_array, "results");
    need(r, "mistakes", &json::is_array, "results");
    need(r, "finished", &json::is_boolean, "results");
    max = r.value("max_score", 0.0);
    return r.value("score", 0.0);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3 && argc != 5) {
        std::fprintf(stderr, "usage: check_autograder_json FORMAT FILE [EXPECT_SCORE EXPECT_MAX]\n");
        return 2;
    }
    const std::string format = argv[1];
    std::ifstream in(argv[2]);
    const json r = json::parse(in, nullptr, false);
    if (r.is_discarded() || !r.is_object()) {
        std::printf("FAIL: %s is not a JSON object\n", argv[2]);
        return 1;
    }
    double max = 0;
    const double score = format == "gradescope" ? gradescope(r, max) : format == "github" ? github(r, max)
                         : format == "prairielearn" ? prairielearn(r, max) : tessera(r, max);
    if (argc == 5) {
        if (score != std::stod(argv[3])) fail("score " + std::to_string(score) + ", expected " + argv[3]);
        if (max != std::stod(argv[4])) fail("max " + std::to_string(max) + ", expected " + argv[4]);
    }
    if (failures == 0) std::printf("%s: valid %s results, %g/%g\n", argv[2], format.c_str(), score, max);
    return failures ? 1 : 0;
}
