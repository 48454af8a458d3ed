// Runs `tessera render` on every file of the malformed corpus (and the fuzzer's regression
// files) and checks the outcome: exit 0 with an image, or exit 2 with a message that names
// the file and no output left behind. A crash, a hang (60 s), running out of the 4 GiB
// address-space limit, or any other status fails. Prints outcomes by kind.
//   tessera_run_corpus TESSERA CORPUS_DIR REGRESSION_DIR OUT_DIR
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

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

Outcome run_one(const std::string& tessera, const fs::path& input, const fs::path& out) {
    fs::remove_all(out);
    const fs::path log = out.string() + ".log";
    const pid_t pid = fork();
    if (pid == 0) {
        const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        dup2(fd, 1);
        dup2(fd, 2);
        if (kLimitAddressSpace) {
            const rlimit lim{rlim_t{4} << 30, rlim_t{4} << 30};
            setrlimit(RLIMIT_AS, &lim);
        }
        execl(tessera.c_str(), tessera.c_str(), "render", input.c_str(), "--width", "32", "--height", "24", "--threads", "2",
              "--out", out.c_str(), "--quiet", static_cast<char*>(nullptr));
        _exit(127);
    }
    int status = 0;
    const auto start = std::chrono::steady_clock::now();
    bool timed_out = false;
    while (waitpid(pid, &status, WNOHANG) == 0) {
        if (std::chrono::steady_clock::now() - start > std::chrono::seconds(kTimeoutSeconds)) {
            kill(pid, SIGKILL);
            waitpid(pid, &status, 0);
            timed_out = true;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    Outcome o;
    o.message = slurp(log);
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

}  // namespace

int main(int argc, char** argv) {
    if (argc != 5) {
        std::fprintf(stderr, "usage: %s TESSERA CORPUS_DIR REGRESSION_DIR OUT_DIR\n", argv[0]);
        return 2;
    }
    const std::string tessera = argv[1];
    const fs::path corpus = argv[2], regressions = argv[3], out = argv[4];
    std::vector<Case> cases;
    std::ifstream manifest(corpus / "MANIFEST.tsv");
    for (std::string line; std::getline(manifest, line);) {
        const auto a = line.find('\t'), b = line.find('\t', a + 1);
        cases.push_back({line.substr(0, a), (corpus / line.substr(a + 1, b - a - 1)).string(), line.substr(b + 1)});
    }
    if (fs::is_directory(regressions))
        for (const auto& e : fs::directory_iterator(regressions)) cases.push_back({"fuzz_regression", e.path().string(), "a fuzzer finding"});
    fs::create_directories(out);
    std::vector<Outcome> outcomes(cases.size());
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
        for (std::size_t i; (i = next.fetch_add(1)) < cases.size();)
            outcomes[i] = run_one(tessera, cases[i].file, out / ("case" + std::to_string(i)));
    };
    std::thread t1(worker), t2(worker);
    t1.join();
    t2.join();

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
