#include "layout_store.hpp"

#include "compositor/util/state_dir.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace bubbles {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

json similarity_json(const warp::Similarity& s) {
    return {
        {"scale", s.scale}, {"angle", s.angle}, {"x", s.translation.x()}, {"y", s.translation.y()}};
}

json strokes_json(const std::vector<SavedBubble::Stroke>& strokes) {
    json out = json::array();
    for (const auto& st : strokes) {
        json points = json::array();
        for (const auto& p : st.points) points.push_back({p.x(), p.y()});
        out.push_back({{"points", points}, {"rgb", st.rgb}, {"width", st.width}});
    }
    return out;
}

warp::Similarity similarity_of(const json& j) {
    warp::Similarity s;
    s.scale = j.at("scale").get<double>();
    s.angle = j.at("angle").get<double>();
    s.translation = {j.at("x").get<double>(), j.at("y").get<double>()};
    return s;
}

} // namespace

LayoutStore::LayoutStore(std::string dir)
    : dir_(dir.empty() ? state_dir() : std::move(dir))
    , path_(dir_ + "/layout.json") {}

std::vector<SavedBubble> LayoutStore::load(std::string& error) const {
    std::vector<SavedBubble> out;
    std::error_code ec;
    if (!fs::exists(path_, ec)) return out;
    std::ifstream in(path_);
    std::stringstream text;
    text << in.rdbuf();
    try {
        const json doc = json::parse(text.str());
        for (const auto& b : doc.at("bubbles")) {
            SavedBubble s;
            s.app_id = b.at("app_id").get<std::string>();
            s.title = b.at("title").get<std::string>();
            s.content_w = b.at("content_w").get<double>();
            s.content_h = b.at("content_h").get<double>();
            for (const auto& p : b.at("shape"))
                s.shape.push_back({p.at(0).get<double>(), p.at(1).get<double>()});
            const auto& r = b.at("rect");
            s.rect = {r.at(0).get<double>(), r.at(1).get<double>(), r.at(2).get<double>(),
                      r.at(3).get<double>()};
            s.placement = similarity_of(b.at("placement"));
            s.focus_offset = {b.at("focus_offset").at(0).get<double>(),
                              b.at("focus_offset").at(1).get<double>()};
            s.V_delta = b.at("vdelta").get<double>();
            s.D_delta = b.at("ddelta").get<double>();
            s.mode = b.at("mode").get<std::string>();
            s.pose = similarity_of(b.at("pose"));
            // Files written before annotations were kept have none.
            if (b.contains("strokes"))
                for (const auto& st : b.at("strokes")) {
                    SavedBubble::Stroke stroke;
                    for (const auto& p : st.at("points"))
                        stroke.points.push_back({p.at(0).get<double>(), p.at(1).get<double>()});
                    stroke.rgb = st.at("rgb").get<uint32_t>();
                    stroke.width = st.at("width").get<double>();
                    s.strokes.push_back(std::move(stroke));
                }
            // Files written before the layout engine have neither.
            s.pinned = b.value("pinned", false);
            s.cut = b.value("cut", false);
            s.group = b.value("group", std::string());
            if (b.contains("light")) {
                const auto& l = b.at("light");
                s.light = SavedBubble::Light{l.at("rgb").get<uint32_t>() & 0xffffffu,
                                             std::clamp(l.at("intensity").get<double>(), 0.0, 1.0)};
            }
            out.push_back(std::move(s));
        }
    } catch (const std::exception& e) {
        const std::string aside = path_ + ".corrupt";
        fs::rename(path_, aside, ec);
        error = path_ + " is corrupt (" + e.what() + "); moved to " + aside +
                ", starting with defaults";
        return {};
    }
    return out;
}

bool LayoutStore::save(const std::vector<SavedBubble>& bubbles, std::string& error) const {
    json list = json::array();
    for (const auto& s : bubbles) {
        json shape = json::array();
        for (const auto& p : s.shape) shape.push_back({p.x(), p.y()});
        list.push_back({{"app_id", s.app_id},
                        {"title", s.title},
                        {"content_w", s.content_w},
                        {"content_h", s.content_h},
                        {"shape", shape},
                        {"rect", {s.rect.x0, s.rect.y0, s.rect.x1, s.rect.y1}},
                        {"placement", similarity_json(s.placement)},
                        {"focus_offset", {s.focus_offset.x(), s.focus_offset.y()}},
                        {"vdelta", s.V_delta},
                        {"ddelta", s.D_delta},
                        {"mode", s.mode},
                        {"pose", similarity_json(s.pose)},
                        {"strokes", strokes_json(s.strokes)},
                        {"pinned", s.pinned},
                        {"cut", s.cut},
                        {"group", s.group}});
        if (s.light)
            list.back()["light"] = {{"rgb", s.light->rgb}, {"intensity", s.light->intensity}};
    }
    const std::string text = json{{"version", 1}, {"bubbles", list}}.dump(1);
    std::error_code ec;
    fs::create_directories(dir_, ec);
    const std::string temp = path_ + ".tmp";
    // The reason comes with the message (a full disk reads "No space left on device"), and
    // a temporary file that could not be finished is removed: it would hold space the next
    // attempt needs, and the old layout is still whole under its own name.
    const auto fail = [&](const std::string& what, int fd) {
        const int why = errno;
        if (fd >= 0) ::close(fd);
        ::unlink(temp.c_str());
        error = what + ": " + std::strerror(why);
        return false;
    };
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    if (fd < 0) return fail("cannot write " + temp, -1);
    size_t at = 0;
    while (at < text.size()) {
        const ssize_t n = ::write(fd, text.data() + at, text.size() - at);
        if (n <= 0) {
            if (n == 0) errno = ENOSPC;
            return fail("cannot write " + temp, fd);
        }
        at += static_cast<size_t>(n);
    }
    // The data reach the disk before the name points at them.
    if (::fsync(fd) != 0) return fail("cannot write " + temp, fd);
    ::close(fd);
    if (std::rename(temp.c_str(), path_.c_str()) != 0) return fail("cannot replace " + path_, -1);
    return true;
}

} // namespace bubbles
