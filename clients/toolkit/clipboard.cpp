#include "clients/toolkit/clipboard.hpp"

#include <wayland-client.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace bubbles::client {

namespace {

Clipboard& self(void* data) {
    return *static_cast<Clipboard*>(data);
}

// Text types in the order taken; the first one a source offers is read.
constexpr const char* text_types[] = {"text/plain;charset=utf-8", "UTF8_STRING", "text/plain",
                                      "TEXT", "STRING"};

bool is_text_type(const char* mime) {
    return std::any_of(std::begin(text_types), std::end(text_types),
                       [&](const char* t) { return std::strcmp(t, mime) == 0; });
}

const wl_data_offer_listener offer_listener = {
    .offer = [](void* data, wl_data_offer* offer,
                const char* mime) { self(data).on_mime_type(offer, mime); },
    .source_actions = [](void*, wl_data_offer*, uint32_t) {},
    .action = [](void*, wl_data_offer*, uint32_t) {},
};

const wl_data_device_listener device_listener = {
    .data_offer = [](void* data, wl_data_device*,
                     wl_data_offer* offer) { self(data).on_offer(offer); },
    .enter = [](void*, wl_data_device*, uint32_t, wl_surface*, wl_fixed_t, wl_fixed_t,
                wl_data_offer*) {},
    .leave = [](void*, wl_data_device*) {},
    .motion = [](void*, wl_data_device*, uint32_t, wl_fixed_t, wl_fixed_t) {},
    .drop = [](void*, wl_data_device*) {},
    .selection = [](void* data, wl_data_device*,
                    wl_data_offer* offer) { self(data).on_selection(offer); },
};

const wl_data_source_listener source_listener = {
    .target = [](void*, wl_data_source*, const char*) {},
    .send = [](void* data, wl_data_source*, const char* mime,
               int32_t fd) { self(data).on_send(mime, fd); },
    .cancelled = [](void* data, wl_data_source* source) { self(data).on_cancelled(source); },
    .dnd_drop_performed = [](void*, wl_data_source*) {},
    .dnd_finished = [](void*, wl_data_source*) {},
    .action = [](void*, wl_data_source*, uint32_t) {},
};

} // namespace

Clipboard::Clipboard(wl_data_device_manager* manager, wl_seat* seat,
                     std::function<void(const std::string&)> text)
    : text_(std::move(text))
    , manager_(manager) {
    device_ = wl_data_device_manager_get_data_device(manager, seat);
    wl_data_device_add_listener(device_, &device_listener, this);
}

Clipboard::~Clipboard() {
    if (reading_fd_ >= 0) close(reading_fd_);
    for (const Offer& o : offers_) wl_data_offer_destroy(o.offer);
    if (source_) wl_data_source_destroy(source_);
    if (device_) wl_data_device_release(device_);
}

void Clipboard::on_offer(wl_data_offer* offer) {
    offers_.push_back({offer, std::nullopt});
    wl_data_offer_add_listener(offer, &offer_listener, this);
}

void Clipboard::on_mime_type(wl_data_offer* offer, const char* mime) {
    for (Offer& o : offers_)
        if (o.offer == offer && is_text_type(mime)) {
            // The better type wins, whatever order the source lists them in.
            const auto rank = [](const std::string& t) {
                return std::find_if(std::begin(text_types), std::end(text_types),
                                    [&](const char* k) { return t == k; }) -
                       std::begin(text_types);
            };
            if (!o.text_type || rank(mime) < rank(*o.text_type)) o.text_type = mime;
        }
}

void Clipboard::on_selection(wl_data_offer* offer) {
    std::optional<std::string> type;
    std::erase_if(offers_, [&](const Offer& o) {
        if (o.offer == offer) {
            type = o.text_type;
            return false;
        }
        wl_data_offer_destroy(o.offer); // offers for earlier selections or drags
        return true;
    });
    if (!offer || !type) return;
    int fds[2];
    if (pipe2(fds, O_CLOEXEC | O_NONBLOCK) != 0) return;
    wl_data_offer_receive(offer, type->c_str(), fds[1]);
    close(fds[1]);
    if (reading_fd_ >= 0) close(reading_fd_);
    reading_fd_ = fds[0];
    reading_.clear();
}

void Clipboard::read_some() {
    if (reading_fd_ < 0) return;
    char chunk[4096];
    while (true) {
        const ssize_t n = read(reading_fd_, chunk, sizeof chunk);
        if (n > 0) {
            reading_.append(chunk, size_t(n));
            continue;
        }
        if (n < 0 && (errno == EAGAIN || errno == EINTR)) return;
        break; // end of the text, or the source went
    }
    close(reading_fd_);
    reading_fd_ = -1;
    // Our own selection comes back as an offer too; it is not news.
    if (!(source_ && reading_ == source_text_)) text_(reading_);
}

void Clipboard::set(const std::string& text, uint32_t serial) {
    if (source_) wl_data_source_destroy(source_);
    source_ = wl_data_device_manager_create_data_source(manager_);
    source_text_ = text;
    wl_data_source_add_listener(source_, &source_listener, this);
    for (const char* t : text_types) wl_data_source_offer(source_, t);
    wl_data_device_set_selection(device_, source_, serial);
}

void Clipboard::on_send(const char*, int fd) {
    // The text is small and the reader waits for it: written whole, then closed.
    const char* p = source_text_.data();
    size_t left = source_text_.size();
    while (left > 0) {
        const ssize_t n = write(fd, p, left);
        if (n <= 0 && errno != EINTR) break;
        if (n > 0) {
            p += n;
            left -= size_t(n);
        }
    }
    close(fd);
}

void Clipboard::on_cancelled(wl_data_source* source) {
    if (source != source_) return;
    wl_data_source_destroy(source_);
    source_ = nullptr;
}

} // namespace bubbles::client
