#include "clients/vnc/password.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

namespace bubbles::vnc {

std::optional<std::string> read_password_file(const std::string& path, std::string& error) {
    std::ifstream in(path);
    if (!in) {
        error = "cannot read the password file " + path + ": " + std::strerror(errno);
        return std::nullopt;
    }
    struct stat st {};
    if (stat(path.c_str(), &st) == 0 && (st.st_mode & (S_IRGRP | S_IROTH)))
        std::fprintf(stderr, "bubble-vnc: warning: others can read the password file %s\n",
                     path.c_str());
    std::string line;
    std::getline(in, line);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return line;
}

std::optional<std::string> ask_password(const std::string& prompt) {
    const int tty = open("/dev/tty", O_RDWR | O_CLOEXEC);
    if (tty < 0) return std::nullopt;
    termios saved{};
    const bool is_terminal = tcgetattr(tty, &saved) == 0;
    if (is_terminal) {
        termios quiet = saved;
        quiet.c_lflag &= tcflag_t(~ECHO);
        tcsetattr(tty, TCSAFLUSH, &quiet);
    }
    (void)!write(tty, prompt.data(), prompt.size());
    std::string line;
    char c = 0;
    while (read(tty, &c, 1) == 1 && c != '\n') line.push_back(c);
    (void)!write(tty, "\n", 1);
    if (is_terminal) tcsetattr(tty, TCSAFLUSH, &saved);
    close(tty);
    return line;
}

} // namespace bubbles::vnc
