// bubble-agenda FILE [--days N] [--size WxH]: the coming events of an iCalendar or plain-text
// file (see agenda.hpp), read again whenever the file changes. Lines that cannot be read are
// reported as FILE:LINE: why, once per change of the file, and left out.
#include "clients/widgets/agenda.hpp"
#include "clients/widgets/widget_window.hpp"

#include <pango/pangocairo.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/stat.h>

using namespace bubbles::widgets;

namespace {

class AgendaWidget {
public:
    AgendaWidget(std::string path, int days)
        : path_(std::move(path))
        , days_(days) {}

    // Reads the file again if it changed; true when there is something new to show.
    bool refresh() {
        struct stat st {};
        const bool readable = stat(path_.c_str(), &st) == 0;
        const auto stamp = readable ? st.st_mtim.tv_sec * 1000000000ll + st.st_mtim.tv_nsec : -1;
        const std::time_t minute = std::time(nullptr) / 60;
        if (stamp == stamp_ && readable == readable_ && minute == minute_) return false;
        const bool file_changed = stamp != stamp_ || readable != readable_;
        stamp_ = stamp;
        readable_ = readable;
        minute_ = minute;
        if (!file_changed) return true; // a new minute: past events go
        std::ifstream in(path_);
        if (!readable || !in) {
            std::fprintf(stderr, "bubble-agenda: cannot read %s\n", path_.c_str());
            agenda_ = Agenda{};
            error_ = "cannot read " + path_;
            return true;
        }
        std::stringstream text;
        text << in.rdbuf();
        agenda_ = parse_agenda(text.str());
        error_.clear();
        for (const AgendaProblem& p : agenda_.problems)
            std::fprintf(stderr, "%s:%d: %s (left out)\n", path_.c_str(), p.line,
                         p.message.c_str());
        return true;
    }

    std::string title() const {
        const size_t n = upcoming(agenda_, std::time(nullptr), days_).size();
        return "Agenda: " + std::to_string(n) + (n == 1 ? " event" : " events");
    }

    void draw(cairo_t* cr, int width, int height) const {
        cairo_set_source_rgb(cr, 0.98, 0.97, 0.93);
        cairo_paint(cr);
        cairo_set_source_rgb(cr, 0.2, 0.35, 0.55);
        cairo_rectangle(cr, 0, 0, width, 44);
        cairo_fill(cr);
        PangoLayout* layout = pango_cairo_create_layout(cr);
        const auto show = [&](const std::string& text, const char* font, double x, double y,
                              double r, double g, double b) {
            PangoFontDescription* desc = pango_font_description_from_string(font);
            pango_layout_set_font_description(layout, desc);
            pango_font_description_free(desc);
            pango_layout_set_width(layout, int((width - x - 12) * PANGO_SCALE));
            pango_layout_set_ellipsize(layout, PANGO_ELLIPSIZE_END);
            pango_layout_set_text(layout, text.c_str(), int(text.size()));
            cairo_set_source_rgb(cr, r, g, b);
            cairo_move_to(cr, x, y);
            pango_cairo_show_layout(cr, layout);
            int w = 0, h = 0;
            pango_layout_get_pixel_size(layout, &w, &h);
            return h;
        };
        show("Agenda", "Sans Bold 16", 14, 10, 1, 1, 1);
        double y = 56;
        const std::time_t now = std::time(nullptr);
        const auto events = upcoming(agenda_, now, days_);
        if (!error_.empty())
            show(error_, "Sans Italic 11", 14, y, 0.6, 0.1, 0.1);
        else if (events.empty())
            show("Nothing planned", "Sans Italic 11", 14, y, 0.4, 0.4, 0.4);
        for (const AgendaEvent& e : events) {
            if (y > height - 20) break;
            std::tm t{};
            localtime_r(&e.start, &t);
            char when[64];
            std::strftime(when, sizeof when, e.all_day ? "%a %e %b" : "%a %e %b  %H:%M", &t);
            show(when, "Sans Bold 10", 14, y, 0.2, 0.35, 0.55);
            y += 17;
            std::string what = e.summary.empty() ? "(no title)" : e.summary;
            if (!e.location.empty()) what += " — " + e.location;
            y += show(what, "Sans 11", 14, y, 0.1, 0.1, 0.1) + 10;
        }
        g_object_unref(layout);
    }

private:
    std::string path_;
    int days_;
    Agenda agenda_;
    std::string error_;
    long long stamp_ = -2;
    bool readable_ = false;
    std::time_t minute_ = 0;
};

int usage(const std::string& why) {
    std::fprintf(stderr,
                 "bubble-agenda: %s\nusage: bubble-agenda FILE.ics|FILE.txt [--days N] "
                 "[--size WxH]\n",
                 why.c_str());
    return 2;
}

} // namespace

int main(int argc, char** argv) {
    std::string path;
    int days = 7, width = 320, height = 400;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--help" || a == "-h") {
            std::printf("usage: bubble-agenda FILE.ics|FILE.txt [--days N] [--size WxH]\n");
            return 0;
        }
        if (a == "--days" && i + 1 < argc) {
            days = std::atoi(argv[++i]);
            if (days < 1 || days > 366) return usage("--days takes 1 to 366");
        } else if (a == "--size" && i + 1 < argc) {
            char tail = 0;
            if (std::sscanf(argv[++i], "%dx%d%c", &width, &height, &tail) != 2 || width < 120 ||
                height < 120 || width > 4096 || height > 4096)
                return usage("--size takes WxH, 120 to 4096 each");
        } else if (path.empty() && !a.empty() && a[0] != '-') {
            path = a;
        } else {
            return usage("unexpected argument '" + a + "'");
        }
    }
    if (path.empty()) return usage("which file?");
    try {
        AgendaWidget agenda(path, days);
        agenda.refresh();
        WidgetWindow* window = nullptr;
        WidgetWindow w(
            "bubble-agenda", agenda.title(), width, height, std::chrono::seconds(1),
            [&](cairo_t* cr, int wd, int ht) { agenda.draw(cr, wd, ht); },
            [&] {
                if (!agenda.refresh()) return false;
                if (window) window->set_title(agenda.title());
                return true;
            });
        window = &w;
        return w.run();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bubble-agenda: %s\n", e.what());
        return 1;
    }
}
