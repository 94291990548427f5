// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// A display for tests that open windows: DISPLAY when set, else a private Xvfb server (Mesa
// renders OpenGL in software) started here and stopped by the destructor.

#include <csignal>
#include <cstdlib>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#if defined(__SANITIZE_ADDRESS__)
#include <dlfcn.h>
#endif

namespace quadrobot::testing {

/// Under AddressSanitizer only. Mesa's GLX loads its software driver (swrast_dri.so, what
/// renders under Xvfb) with dlopen and dlcloses it when the display connection closes; blocks
/// the driver keeps in its own globals then look to LeakSanitizer, at exit, like leaks from an
/// "unknown module" (so no suppression can name them). Loading the driver once more with
/// RTLD_NODELETE keeps it mapped: those blocks stay reachable, and nothing of ours is hidden.
inline void keepMesaDriverResident() {
#if defined(__SANITIZE_ADDRESS__)
    static const bool kept = [] {
        for (const char *dir : {"/usr/lib/x86_64-linux-gnu/dri", "/usr/lib/aarch64-linux-gnu/dri",
                                "/usr/lib64/dri", "/usr/lib/dri"}) {
            const std::string path = std::string(dir) + "/swrast_dri.so";
            if (dlopen(path.c_str(), RTLD_NOW | RTLD_NODELETE))
                return true;
        }
        return false;
    }();
    (void)kept;
#endif
}

class XvfbDisplay {
public:
    XvfbDisplay() {
        keepMesaDriverResident();
        if (const char *d = std::getenv("DISPLAY"); d && *d) {
            m_name = d;
            return;
        }
        int fds[2];
        if (pipe(fds) != 0)
            return;
        m_pid = fork();
        if (m_pid == 0) {
            close(fds[0]);
            const std::string fd = std::to_string(fds[1]);
            execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1280x1024x24",
                   "-nolisten", "tcp", static_cast<char *>(nullptr));
            _exit(127);
        }
        close(fds[1]);
        char buf[32] = {};
        ssize_t n = 0;
        std::string number;
        while ((n = read(fds[0], buf, sizeof buf - 1)) > 0) {
            number.append(buf, static_cast<size_t>(n));
            if (number.find('\n') != std::string::npos)
                break;
        }
        close(fds[0]);
        while (!number.empty() && (number.back() == '\n' || number.back() == ' '))
            number.pop_back();
        if (number.empty())
            return;
        m_name = ":" + number;
        setenv("DISPLAY", m_name.c_str(), 1);
    }
    ~XvfbDisplay() {
        if (m_pid > 0) {
            kill(m_pid, SIGTERM);
            waitpid(m_pid, nullptr, 0);
            unsetenv("DISPLAY");
        }
    }
    XvfbDisplay(const XvfbDisplay &) = delete;
    XvfbDisplay &operator=(const XvfbDisplay &) = delete;
    /// Empty when neither DISPLAY nor Xvfb is available.
    const std::string &name() const { return m_name; }

private:
    std::string m_name;
    pid_t m_pid = -1;
};

} // namespace quadrobot::testing
