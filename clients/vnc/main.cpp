// bubble-vnc HOST[:PORT] [--password-file FILE] [--jpeg-quality N] [--trace-pixel X,Y]
// [--verbose]: a remote desktop over RFB as an ordinary Wayland window, hence a bubble.
#include "clients/vnc/password.hpp"
#include "clients/vnc/vnc_connection.hpp"
#include "clients/vnc/vnc_window.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

using namespace bubbles::vnc;

namespace {

int usage_error(const std::string& why) {
    std::fprintf(stderr,
                 "bubble-vnc: %s\nusage: bubble-vnc HOST[:PORT] [--password-file FILE] "
                 "[--jpeg-quality 0-9] [--trace-pixel X,Y] [--verbose]\n",
                 why.c_str());
    return 2;
}

} // namespace

int main(int argc, char** argv) {
    VncConnection::Options connection;
    VncWindow::Options window;
    std::string address;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        const bool has_value = i + 1 < argc;
        if (arg == "--help" || arg == "-h") {
            std::printf("usage: bubble-vnc HOST[:PORT] [--password-file FILE] [--jpeg-quality 0-9] "
                        "[--trace-pixel X,Y] [--verbose]\n");
            return 0;
        }
        if (arg == "--password-file" && has_value) {
            std::string error;
            connection.password = read_password_file(argv[++i], error);
            if (!connection.password) {
                std::fprintf(stderr, "bubble-vnc: %s\n", error.c_str());
                return 2;
            }
        } else if (arg == "--jpeg-quality" && has_value) {
            char* end = nullptr;
            const long q = std::strtol(argv[++i], &end, 10);
            if (*end != '\0' || q < 0 || q > 9)
                return usage_error("--jpeg-quality takes a number from 0 to 9");
            connection.jpeg_quality = int(q);
        } else if (arg == "--trace-pixel" && has_value) {
            int x = 0, y = 0;
            char tail = 0;
            if (std::sscanf(argv[++i], "%d,%d%c", &x, &y, &tail) != 2 || x < 0 || y < 0)
                return usage_error("--trace-pixel takes X,Y");
            window.trace_pixel = std::make_pair(x, y);
        } else if (arg == "--verbose") {
            connection.verbose = true;
        } else if (arg == "--password") {
            return usage_error("a password is never taken from the command line: use "
                               "--password-file, or type it when asked");
        } else if (!arg.empty() && arg[0] != '-' && address.empty()) {
            address = arg;
        } else {
            return usage_error("unexpected argument '" + arg + "'");
        }
    }
    if (address.empty()) return usage_error("which server? give HOST[:PORT]");
    std::string error;
    const auto endpoint = Endpoint::parse(address, error);
    if (!endpoint) return usage_error(error);
    connection.endpoint = *endpoint;
    window.title = endpoint->text();
    try {
        VncConnection link(connection);
        VncWindow view(link, window);
        return view.run();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bubble-vnc: %s\n", e.what());
        return 1;
    }
}
