// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// A display for tests that open windows: DISPLAY when set, else a private Xvfb server (Mesa
// renders OpenGL in software) started here and stopped by the destructor.

#include <csignal>
#include <cstdlib>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace quadrobot::testing {

class XvfbDisplay {
public:
    XvfbDisplay() {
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
