#pragma once
// A grader's results for the platforms courses grade on, from one list of checks:
//   json          Tessera's own: every check with its points and message, and the mistakes
//                 found (PrairieLearn, Canvas scripts, a spreadsheet: map from this);
//   gradescope    results/results.json as Gradescope's autograder specification defines it
//                 (one tests[] entry per check: name, number, score, max_score, status,
//                 output, visibility; the total score);
//   github        a GitHub Classroom runner result ({"version": 1, "status", "max_score",
//                 "tests": [...]}, as education/autograding-command-grader writes it,
//                 before base64) so one step can report partial credit;
//   prairielearn  an external grader's results.json (score in [0, 1], gradable, tests[]).
// docs: labs/README.md, "Grading on Gradescope, GitHub Classroom, PrairieLearn".
#include <string>
#include <vector>

namespace tessera::lab {

struct CheckResult {
    std::string number;  // "3.2": lab 3, check 2
    std::string name;
    int points = 0, earned = 0;
    std::string output;  // why it failed ("" when it passed)
};

struct MistakeFound {
    std::string id, description, evidence;
};

struct GradeReport {
    std::string lab, title;
    std::vector<CheckResult> checks;
    std::vector<MistakeFound> mistakes;
    double seconds = 0.0;
    bool finished = false;  // false while checks are still running (a crash leaves it so)
};

// The points earned and the points possible over the checks that ran.
int earned_points(const GradeReport& report);
int possible_points(const GradeReport& report);

// "text", "json", "gradescope", "github" or "prairielearn"; false for anything else.
bool is_report_format(const std::string& format);

// The report as `format` (not "text"): the JSON document, indented.
std::string render_report(const GradeReport& report, const std::string& format);

}  // namespace tessera::lab
