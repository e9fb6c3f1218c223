// The seat's selection as text, for a client with a window: what the compositor offers is read
// through a pipe without blocking the client's loop, and text the client sets is served to
// whoever pastes it.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

struct wl_data_device_manager;
struct wl_data_device;
struct wl_data_offer;
struct wl_data_source;
struct wl_seat;

namespace bubbles::client {

class Clipboard {
public:
    // text is called with each new selection that has text in it.
    Clipboard(wl_data_device_manager* manager, wl_seat* seat,
              std::function<void(const std::string&)> text);
    ~Clipboard();
    Clipboard(const Clipboard&) = delete;
    Clipboard& operator=(const Clipboard&) = delete;

    // Makes text the selection; serial is that of the input event that caused it.
    void set(const std::string& text, uint32_t serial);
    // The pipe being read, for the client's poll (-1 when none).
    int reading_fd() const { return reading_fd_; }
    // Reads what is there; the text is delivered when the writer closes the pipe.
    void read_some();

    // Listener entry points.
    void on_offer(wl_data_offer* offer);
    void on_mime_type(wl_data_offer* offer, const char* mime);
    void on_selection(wl_data_offer* offer);
    void on_send(const char* mime, int fd);
    void on_cancelled(wl_data_source* source);

private:
    struct Offer {
        wl_data_offer* offer;
        std::optional<std::string> text_type;
    };
    std::function<void(const std::string&)> text_;
    wl_data_device* device_ = nullptr;
    wl_data_device_manager* manager_ = nullptr;
    std::vector<Offer> offers_;
    wl_data_source* source_ = nullptr;
    std::string source_text_;
    int reading_fd_ = -1;
    std::string reading_;
};

} // namespace bubbles::client
