// Where bubble-vnc gets a server's password: a file, or the terminal it was started from;
// never its command line, which every user of the machine can read.
#pragma once

#include <optional>
#include <string>

namespace bubbles::vnc {

// The file's first line; nullopt with the reason in error when it cannot be read.
std::optional<std::string> read_password_file(const std::string& path, std::string& error);
// Asks on the controlling terminal with echo off; nullopt when there is none.
std::optional<std::string> ask_password(const std::string& prompt);

} // namespace bubbles::vnc
