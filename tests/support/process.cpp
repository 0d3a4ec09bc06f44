#include "process.hpp"
#include "test_config.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

namespace ms::test {

namespace {
std::string slurp(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}
}  // namespace

std::string outputDir(const std::string& name) {
    const std::filesystem::path dir = std::filesystem::path(MATHSYNTH_TEST_OUTPUT_DIR) / name;
    std::filesystem::create_directories(dir);
    return dir.string();
}

ProcessResult runProcess(const std::vector<std::string>& argv, const std::vector<std::string>& extraEnv,
                         int timeoutSec) {
    ProcessResult r;
    char outTpl[] = "/tmp/mathsynth-out-XXXXXX";
    char errTpl[] = "/tmp/mathsynth-err-XXXXXX";
    const int outFd = mkstemp(outTpl), errFd = mkstemp(errTpl);
    const pid_t pid = fork();
    if (pid == 0) {
        dup2(outFd, 1);
        dup2(errFd, 2);
        const int devNull = open("/dev/null", O_RDONLY);
        dup2(devNull, 0);
        setpgid(0, 0);
        // Demos speak the language of the environment: tests read English unless they ask
        // otherwise (through extraEnv or --lang), whatever the developer's locale.
        for (const char* v : {"LANGUAGE", "LC_ALL", "LC_MESSAGES", "LANG"}) unsetenv(v);
        // Every demo a test runs has GL debug output on (--gl-debug): any GL error fails it.
        setenv("MATHSYNTH_GL_DEBUG", "1", 1);
        // Nor the developer's own presets (~/.config/mathsynth/ID.presets): a test sees the
        // built-in presets only, unless it gives a presets file of its own.
        setenv("XDG_CONFIG_HOME", (std::string(MATHSYNTH_TEST_OUTPUT_DIR) + "/no-config").c_str(), 1);
        for (const auto& e : extraEnv) {
            if (!e.empty() && e[0] == '-') unsetenv(e.c_str() + 1);
            else putenv(const_cast<char*>(e.c_str()));
        }
        std::vector<char*> args;
        for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
        args.push_back(nullptr);
        execvp(args[0], args.data());
        _exit(127);
    }
    int status = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(timeoutSec);
    while (true) {
        const pid_t w = waitpid(pid, &status, WNOHANG);
        if (w == pid) break;
        if (std::chrono::steady_clock::now() > deadline) {
            kill(-pid, SIGKILL);
            kill(pid, SIGKILL);
            waitpid(pid, &status, 0);
            r.timedOut = true;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (!r.timedOut && WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
    close(outFd);
    close(errFd);
    r.out = slurp(outTpl);
    r.err = slurp(errTpl);
    unlink(outTpl);
    unlink(errTpl);
    return r;
}

}  // namespace ms::test
