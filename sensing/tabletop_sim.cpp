#include "tabletop_sim.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <random>
#include <sstream>

namespace bubbles::sensing {

namespace {

using nlohmann::json;

// Reading a scene: every value checked, the error naming where it is.
class SceneReader {
public:
    std::string error;

    double number(const json& j, const char* key, double fallback, const std::string& where,
                  double lo = -1e9, double hi = 1e9) {
        if (!j.contains(key)) return fallback;
        const json& v = j[key];
        if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < lo ||
            v.get<double>() > hi) {
            fail(where + "." + key + " must be a number from " + text(lo) + " to " + text(hi));
            return fallback;
        }
        return v.get<double>();
    }
    warp::Vec2 pair(const json& j, const char* key, warp::Vec2 fallback, const std::string& where) {
        if (!j.contains(key)) return fallback;
        const json& v = j[key];
        if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
            fail(where + "." + key + " must be [x, y]");
            return fallback;
        }
        return {v[0].get<double>(), v[1].get<double>()};
    }
    void fail(std::string message) {
        if (error.empty()) error = std::move(message);
    }

private:
    static std::string text(double v) {
        std::ostringstream s;
        s << v;
        return s.str();
    }
};

// The object's footprint at time t, drawn into a mask of the table's size. OpenCV's
// rasteriser with sub-pixel vertices (4 fractional bits): a pixel is in when its centre is,
// to within a sixteenth of a pixel.
cv::Mat1b footprint(const SimObject& o, const warp::Vec2& offset, cv::Size size) {
    cv::Mat1b m(size, uchar(0));
    constexpr int shift = 4;
    constexpr double one = 1 << shift;
    const auto fixed = [&](double x, double y) {
        return cv::Point(int(std::lround((x + offset.x()) * one)),
                         int(std::lround((y + offset.y()) * one)));
    };
    switch (o.shape) {
    case SimObject::Shape::box: {
        // Pixel centres from x0 to x1 - 1 inclusive: the box's half-open extent.
        const double x0 = o.points[0].x(), y0 = o.points[0].y();
        const double x1 = x0 + o.points[1].x() - 1, y1 = y0 + o.points[1].y() - 1;
        const std::vector<cv::Point> corners = {fixed(x0, y0), fixed(x1, y0), fixed(x1, y1),
                                                fixed(x0, y1)};
        cv::fillConvexPoly(m, corners, 255, cv::LINE_8, shift);
        break;
    }
    case SimObject::Shape::disc:
        cv::circle(m, fixed(o.points[0].x(), o.points[0].y()),
                   int(std::lround(o.points[1].x() * one)), 255, cv::FILLED, cv::LINE_8, shift);
        break;
    case SimObject::Shape::polygon: {
        std::vector<cv::Point> corners;
        for (const auto& p : o.points) corners.push_back(fixed(p.x(), p.y()));
        cv::fillPoly(m, std::vector<std::vector<cv::Point>>{corners}, 255, cv::LINE_8, shift);
        break;
    }
    }
    return m;
}

bool present(double appears, double vanishes, double t) {
    return t >= appears && t < vanishes;
}

} // namespace

std::optional<SimScene> parse_scene(const std::string& text, std::string& error) {
    const json doc = json::parse(text, nullptr, false);
    if (doc.is_discarded() || !doc.is_object()) {
        error = "a scene is a JSON object";
        return std::nullopt;
    }
    SceneReader r;
    SimScene s;
    const warp::Vec2 table = r.pair(doc, "table", {640, 480}, "scene");
    s.table_width = int(table.x());
    s.table_height = int(table.y());
    if (r.error.empty() && (s.table_width < 16 || s.table_height < 16 || s.table_width > 8192 ||
                            s.table_height > 8192))
        r.fail("scene.table must be 16 to 8192 pixels a side");
    s.table_albedo = r.number(doc, "table_albedo", s.table_albedo, "scene", 0, 1);
    s.ambient = r.number(doc, "ambient", s.ambient, "scene", 0, 1);
    s.parallax = r.pair(doc, "parallax", s.parallax, "scene");
    s.shadow = r.pair(doc, "shadow", s.shadow, "scene");
    s.fps = r.number(doc, "fps", s.fps, "scene", 0.1, 1000);
    s.seed = unsigned(r.number(doc, "seed", 1, "scene", 0, 1e9));
    if (doc.contains("projector")) {
        const json& pr = doc["projector"];
        if (pr != "own" && pr != "compositor")
            r.fail("scene.projector must be \"own\" (its stripes) or \"compositor\"");
        s.projected_only = pr == "compositor";
    }
    if (doc.contains("stripes")) {
        const json& st = doc["stripes"];
        s.stripe_period = r.number(st, "period", s.stripe_period, "scene.stripes", 2, 1000);
        s.stripe_orientation = r.number(st, "orientation", 0, "scene.stripes", -360, 360);
        s.stripe_contrast = r.number(st, "contrast", s.stripe_contrast, "scene.stripes", 0, 1);
    }
    s.camera_width = s.table_width;
    s.camera_height = s.table_height;
    if (doc.contains("camera")) {
        const json& c = doc["camera"];
        const warp::Vec2 size =
            r.pair(c, "size", {double(s.camera_width), double(s.camera_height)}, "scene.camera");
        s.camera_width = int(size.x());
        s.camera_height = int(size.y());
        s.blur = r.number(c, "blur", s.blur, "scene.camera", 0, 20);
        s.noise = r.number(c, "noise", s.noise, "scene.camera", 0, 100);
        s.gain = r.number(c, "gain", s.gain, "scene.camera", 0, 10);
        if (c.contains("homography")) {
            const json& h = c["homography"];
            bool ok = h.is_array() && h.size() == 3;
            for (size_t i = 0; ok && i < 3; ++i) {
                ok = h[i].is_array() && h[i].size() == 3;
                for (size_t k = 0; ok && k < 3; ++k) {
                    ok = h[i][k].is_number();
                    if (ok) s.table_to_camera(int(i), int(k)) = h[i][k].get<double>();
                }
            }
            if (!ok) r.fail("scene.camera.homography must be 3 rows of 3 numbers");
        }
    }
    if (doc.contains("objects")) {
        if (!doc["objects"].is_array()) r.fail("scene.objects must be an array");
        int i = 0;
        for (const json& o : doc["objects"].is_array() ? doc["objects"] : json::array()) {
            const std::string where = "scene.objects[" + std::to_string(i++) + "]";
            SimObject obj;
            obj.name = o.value("name", where);
            if (o.contains("box")) {
                const json& b = o["box"];
                if (!b.is_array() || b.size() != 4 || !b[0].is_number() || !b[1].is_number() ||
                    !b[2].is_number() || !b[3].is_number() || b[2].get<double>() <= 0 ||
                    b[3].get<double>() <= 0) {
                    r.fail(where + ".box must be [x, y, width, height] with a positive size");
                    continue;
                }
                obj.shape = SimObject::Shape::box;
                obj.points = {{b[0].get<double>(), b[1].get<double>()},
                              {b[2].get<double>(), b[3].get<double>()}};
            } else if (o.contains("disc")) {
                const json& d = o["disc"];
                if (!d.is_array() || d.size() != 3 || !d[0].is_number() || !d[1].is_number() ||
                    !d[2].is_number() || d[2].get<double>() <= 0) {
                    r.fail(where + ".disc must be [x, y, radius] with a positive radius");
                    continue;
                }
                obj.shape = SimObject::Shape::disc;
                obj.points = {{d[0].get<double>(), d[1].get<double>()}, {d[2].get<double>(), 0}};
            } else if (o.contains("polygon")) {
                const json& p = o["polygon"];
                obj.shape = SimObject::Shape::polygon;
                for (const json& q : p.is_array() ? p : json::array())
                    if (q.is_array() && q.size() == 2 && q[0].is_number() && q[1].is_number())
                        obj.points.push_back({q[0].get<double>(), q[1].get<double>()});
                if (!p.is_array() || obj.points.size() < 3 || obj.points.size() != p.size()) {
                    r.fail(where + ".polygon must be at least 3 points [x, y]");
                    continue;
                }
            } else {
                r.fail(where + " needs a box, a disc or a polygon");
                continue;
            }
            obj.albedo = r.number(o, "albedo", obj.albedo, where, 0, 1);
            obj.height = r.number(o, "height", 0, where, 0, 1000);
            obj.unevenness = r.number(o, "unevenness", 0, where, 0, 1000);
            obj.appears = r.number(o, "appears", 0, where, 0, 1e9);
            obj.vanishes = r.number(o, "vanishes", 1e300, where, 0, 1e300);
            obj.velocity = r.pair(o, "velocity", {0, 0}, where);
            obj.obstacle = o.value("obstacle", true);
            s.objects.push_back(std::move(obj));
        }
    }
    if (doc.contains("lasers")) {
        int i = 0;
        for (const json& l : doc["lasers"].is_array() ? doc["lasers"] : json::array()) {
            const std::string where = "scene.lasers[" + std::to_string(i++) + "]";
            SimLaser laser;
            laser.at = r.pair(l, "at", {0, 0}, where);
            laser.velocity = r.pair(l, "velocity", {0, 0}, where);
            laser.appears = r.number(l, "appears", 0, where, 0, 1e9);
            laser.vanishes = r.number(l, "vanishes", 1e300, where, 0, 1e300);
            s.lasers.push_back(laser);
        }
    }
    if (!r.error.empty()) {
        error = r.error;
        return std::nullopt;
    }
    return s;
}

std::optional<SimScene> load_scene(const std::string& path, std::string& error) {
    std::ifstream in(path);
    if (!in) {
        error = path + ": cannot read the scene";
        return std::nullopt;
    }
    std::stringstream text;
    text << in.rdbuf();
    auto scene = parse_scene(text.str(), error);
    if (!scene) error = path + ": " + error;
    return scene;
}

TabletopSimulator::TabletopSimulator(SimScene scene)
    : scene_(std::move(scene)) {
    // Each object's unevenness: smooth noise (a coarse random grid, interpolated), fixed by
    // the scene's seed so that a scene always looks the same.
    std::mt19937 random(scene_.seed);
    std::normal_distribution<float> normal(0, 1);
    const cv::Size table(scene_.table_width, scene_.table_height);
    for (const SimObject& o : scene_.objects) {
        cv::Mat1f coarse(std::max(2, table.height / 6), std::max(2, table.width / 6));
        for (auto& v : coarse) v = normal(random);
        cv::Mat1f fine;
        cv::resize(coarse, fine, table, 0, 0, cv::INTER_CUBIC);
        roughness_.push_back(fine * float(o.unevenness));
    }
    // The stripes do not change: made once, not every frame.
    stripes().convertTo(stripe_light_, CV_32F, 1.0 / 255);
}

cv::Mat1b TabletopSimulator::stripes() const {
    cv::Mat1b out(scene_.table_height, scene_.table_width);
    const double theta = scene_.stripe_orientation * CV_PI / 180;
    const double k = 2 * CV_PI / scene_.stripe_period;
    for (int y = 0; y < out.rows; ++y)
        for (int x = 0; x < out.cols; ++x)
            out(y, x) = cv::saturate_cast<uchar>(
                255 * (0.5 + 0.5 * scene_.stripe_contrast *
                                 std::cos(k * (x * std::cos(theta) + y * std::sin(theta)))));
    return out;
}

SimFrame TabletopSimulator::render(double t, const cv::Mat& projected) const {
    const cv::Size table(scene_.table_width, scene_.table_height);
    cv::Mat1f light_source;
    if (projected.empty() && scene_.projected_only) {
        light_source = cv::Mat1f(table, 0.f);
    } else if (projected.empty()) {
        light_source = stripe_light_;
    } else {
        cv::Mat grey = projected;
        if (projected.channels() == 3) cv::cvtColor(projected, grey, cv::COLOR_BGR2GRAY);
        if (projected.channels() == 4) cv::cvtColor(projected, grey, cv::COLOR_BGRA2GRAY);
        cv::Mat resized;
        cv::resize(grey, resized, table, 0, 0, cv::INTER_AREA);
        resized.convertTo(light_source, CV_32F, 1.0 / 255);
    }
    // The surface: height and albedo of the topmost object at each table pixel.
    cv::Mat1f height(table, 0.f), albedo(table, float(scene_.table_albedo));
    cv::Mat1b truth(table, uchar(0)), shadow(table, uchar(0));
    std::vector<size_t> order;
    for (size_t i = 0; i < scene_.objects.size(); ++i)
        if (present(scene_.objects[i].appears, scene_.objects[i].vanishes, t)) order.push_back(i);
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        return scene_.objects[a].height < scene_.objects[b].height;
    });
    for (size_t i : order) {
        const SimObject& o = scene_.objects[i];
        const warp::Vec2 offset = o.velocity * (t - o.appears);
        const cv::Mat1b mask = footprint(o, offset, table);
        cv::Mat1f raised = roughness_[i] + float(o.height);
        raised.copyTo(height, mask);
        albedo.setTo(float(o.albedo), mask);
        if (o.obstacle) truth |= mask;
        if (o.height > 0) {
            // Its shadow: the footprint displaced along the projector's direction.
            const warp::Vec2 cast = offset + scene_.shadow * o.height;
            cv::Mat1b s = footprint(o, cast, table);
            s.setTo(0, mask);
            shadow |= s;
        }
    }
    // Shadows fall where the surface is lower than what throws them: on the table and on
    // lower objects alike, approximated by the footprint test above.
    truth |= shadow;
    // The light each surface point takes: what the projector meant for a point displaced by
    // the height along the parallax direction.
    cv::Mat1f map_x(table), map_y(table);
    for (int y = 0; y < table.height; ++y)
        for (int x = 0; x < table.width; ++x) {
            map_x(y, x) = float(x - scene_.parallax.x() * double(height(y, x)));
            map_y(y, x) = float(y - scene_.parallax.y() * double(height(y, x)));
        }
    cv::Mat1f light;
    cv::remap(light_source, light, map_x, map_y, cv::INTER_LINEAR, cv::BORDER_REFLECT);
    cv::Mat1f seen(table);
    for (int y = 0; y < table.height; ++y)
        for (int x = 0; x < table.width; ++x) {
            const float direct = shadow(y, x) ? 0.f : light(y, x);
            seen(y, x) =
                albedo(y, x) * float(scene_.ambient + (1 - scene_.ambient) * double(direct));
        }
    // The camera: its homography, its lens, its sensor.
    cv::Mat1f through;
    cv::warpPerspective(seen, through, cv::Mat(scene_.table_to_camera),
                        cv::Size(scene_.camera_width, scene_.camera_height), cv::INTER_LINEAR,
                        cv::BORDER_CONSTANT, 0);
    if (scene_.blur > 0) cv::GaussianBlur(through, through, cv::Size(), scene_.blur);
    cv::Mat1f grey = through * float(255 * scene_.gain);
    cv::Mat3f colour;
    cv::merge(std::vector<cv::Mat1f>{grey, grey, grey}, colour);
    SimFrame frame;
    frame.time = t;
    for (const SimLaser& l : scene_.lasers) {
        if (!present(l.appears, l.vanishes, t)) continue;
        const warp::Vec2 at = l.at + l.velocity * (t - l.appears);
        frame.lasers.push_back(at);
        const cv::Vec3d p = scene_.table_to_camera * cv::Vec3d(at.x(), at.y(), 1);
        const cv::Point2d c(p[0] / p[2], p[1] / p[2]);
        // A laser dot: a small bright red spot, its core saturating the sensor.
        for (int y = int(c.y) - 6; y <= int(c.y) + 6; ++y)
            for (int x = int(c.x) - 6; x <= int(c.x) + 6; ++x) {
                if (x < 0 || y < 0 || x >= colour.cols || y >= colour.rows) continue;
                const double d2 = (x - c.x) * (x - c.x) + (y - c.y) * (y - c.y);
                const float w = float(std::exp(-d2 / (2 * 2.0 * 2.0)));
                cv::Vec3f& px = colour(y, x);
                px[2] += 400 * w;
                px[1] += 60 * w;
                px[0] += 60 * w;
            }
    }
    cv::Mat3f noise(colour.size());
    cv::RNG rng(uint64_t(scene_.seed) * 7919 + uint64_t(std::llround(t * 1000)));
    rng.fill(noise, cv::RNG::NORMAL, 0, scene_.noise);
    colour += noise;
    colour.convertTo(frame.camera, CV_8UC3);
    frame.truth = truth;
    return frame;
}

} // namespace bubbles::sensing
