// Runs `tessera render` on every file of the malformed corpus (and the fuzzer's regression
// files) and checks the outcome: exit 0 with an image, or exit 2 with a message that names
// the file and no output left behind. A crash, a hang (60 s), running out of the 4 GiB
// address-space limit, or any other status fails. Prints outcomes by kind.
//   tessera_run_corpus CORPUS_DIR REGRESSION_DIR OUT_DIR
//
// Each case is its own process, forked from this one, which runs the same command line as
// the `tessera` binary (tessera::cli::run, linked in): a crash, a hang or an exit status is
// that case's alone, as with an exec, but the ~0.5 s the dynamic loader takes to start a
// process that links OpenImageIO is paid once, not 370 times. Two cases run at a time, from
// a single-threaded parent, so nothing is forked while another thread holds a lock.
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli/run.hpp"

namespace fs = std::filesystem;

namespace {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kLimitAddressSpace = false;  // sanitizers reserve terabytes of address space
#else
constexpr bool kLimitAddressSpace = true;
#endif
constexpr int kTimeoutSeconds = 60;

struct Case {
    std::string kind, file, what;
};

struct Outcome {
    std::string status;  // rendered, error, or a failure description
    bool failed = false;
    bool json_path = false;
    std::string message;
};

std::string slurp(const fs::path& p) {
    std::ifstream f(p);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

// Starts one case in a child process; its stdout and stderr go to OUT.log.
pid_t start_case(const fs::path& input, const fs::path& out) {
    fs::remove_all(out);
    const fs::path log = out.string() + ".log";
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid != 0) return pid;
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    if (kLimitAddressSpace) {
        const rlimit lim{rlim_t{4} << 30, rlim_t{4} << 30};
        setrlimit(RLIMIT_AS, &lim);
    }
    std::string args[] = {"tessera", "render", input.string(), "--width", "32", "--height", "24", "--threads", "2",
                          "--out", out.string(), "--quiet"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int code = tessera::cli::run(static_cast<int>(argv.size()) - 1, argv.data());
    std::fflush(nullptr);
    _exit(code);  // not exit(): the parent's atexit handlers and buffers are not the child's
}

// Classifies a finished case from its wait status, its log and what it left in OUT.
Outcome judge(const fs::path& input, const fs::path& out, int status, bool timed_out) {
    Outcome o;
    o.message = slurp(out.string() + ".log");
    if (timed_out) return {"HANG (killed after 60 s)", true, false, o.message};
    if (WIFSIGNALED(status)) return {"CRASH (signal " + std::to_string(WTERMSIG(status)) + ")", true, false, o.message};
    const int code = WEXITSTATUS(status);
    if (code == 0) {
        o.status = "rendered";
        if (!fs::exists(out / "final.png")) o = {"exit 0 without final.png", true, false, o.message};
        return o;
    }
    if (code != 2) return {"exit status " + std::to_string(code), true, false, o.message};
    o.status = "error";
    if (o.message.find("tessera: error: " + input.string()) == std::string::npos)
        return {"error message does not start with the file name", true, false, o.message};
    if (fs::exists(out) && !fs::is_empty(out)) return {"files left behind after an error", true, false, o.message};
    // The message locates the fault: a JSON path, a GLB header or chunk field, or the line and
    // column of a JSON syntax error.
    o.json_path = o.message.find('[') != std::string::npos || o.message.find(": scene:") != std::string::npos ||
                  o.message.find("extensionsRequired") != std::string::npos || o.message.find(": GLB ") != std::string::npos ||
                  (o.message.find("line ") != std::string::npos && o.message.find("column ") != std::string::npos);
    return o;
}

// Runs every case, kParallel at a time, killing any that outlives kTimeoutSeconds.
std::vector<Outcome> run_all(const std::vector<Case>& cases, const fs::path& out) {
    constexpr std::size_t kParallel = 2;
    struct Running {
        std::size_t index;
        std::chrono::steady_clock::time_point started;
        bool killed = false;
    };
    std::vector<Outcome> outcomes(cases.size());
    std::map<pid_t, Running> running;
    auto case_out = [&](std::size_t i) { return out / ("case" + std::to_string(i)); };
    std::size_t next = 0;
    while (next < cases.size() || !running.empty()) {
        while (next < cases.size() && running.size() < kParallel) {
            running[start_case(cases[next].file, case_out(next))] = {next, std::chrono::steady_clock::now()};
            ++next;
        }
        int status = 0;
        const pid_t done = waitpid(-1, &status, WNOHANG);
        if (done > 0) {
            const Running r = running.at(done);
            running.erase(done);
            outcomes[r.index] = judge(cases[r.index].file, case_out(r.index), status, r.killed);
            continue;
        }
        for (auto& [pid, r] : running)
            if (!r.killed && std::chrono::steady_clock::now() - r.started > std::chrono::seconds(kTimeoutSeconds)) {
                kill(pid, SIGKILL);
                r.killed = true;
            }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return outcomes;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: %s CORPUS_DIR REGRESSION_DIR OUT_DIR\n", argv[0]);
        return 2;
    }
    const fs::path corpus = argv[1], regressions = argv[2], out = argv[3];
    std::vector<Case> cases;
    std::ifstream manifest(corpus / "MANIFEST.tsv");
    for (std::string line; std::getline(manifest, line);) {
        const auto a = line.find('\t'), b = line.find('\t', a + 1);
        cases.push_back({line.substr(0, a), (corpus / line.substr(a + 1, b - a - 1)).string(), line.substr(b + 1)});
    }
    if (fs::is_directory(regressions))
        for (const auto& e : fs::directory_iterator(regressions)) cases.push_back({"fuzz_regression", e.path().string(), "a fuzzer finding"});
    fs::create_directories(out);
    const std::vector<Outcome> outcomes = run_all(cases, out);

    struct Tally { int files = 0, rendered = 0, errors = 0, json_path = 0, failed = 0; };
    std::map<std::string, Tally> by_kind;
    int failed = 0;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        Tally& t = by_kind[cases[i].kind];
        ++t.files;
        const Outcome& o = outcomes[i];
        if (o.failed) {
            ++t.failed;
            ++failed;
            std::printf("FAIL %s (%s): %s\n%s\n", cases[i].file.c_str(), cases[i].what.c_str(), o.status.c_str(), o.message.c_str());
        } else if (o.status == "rendered") {
            ++t.rendered;
        } else {
            ++t.errors;
            t.json_path += o.json_path;
        }
    }
    std::printf("%-26s %6s %9s %7s %15s %7s\n", "kind", "files", "rendered", "errors", "locating it", "failed");
    Tally total;
    for (const auto& [kind, t] : by_kind) {
        std::printf("%-26s %6d %9d %7d %15d %7d\n", kind.c_str(), t.files, t.rendered, t.errors, t.json_path, t.failed);
        total.files += t.files;
        total.rendered += t.rendered;
        total.errors += t.errors;
        total.json_path += t.json_path;
        total.failed += t.failed;
    }
    std::printf("%-26s %6d %9d %7d %15d %7d\n", "total", total.files, total.rendered, total.errors, total.json_path, total.failed);
    std::printf("%d passed, %d failed\n", total.files - failed, failed);
    return failed == 0 ? 0 : 1;
}
