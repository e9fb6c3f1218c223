#include "laser_colours.hpp"

#include "sensing/laser_detector.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace bubbles::sensing {

const char* colour_name(LaserColour colour) {
    return colour == LaserColour::green ? "green" : "red";
}

std::optional<LaserColour> colour_named(const std::string& name) {
    if (name == "red") return LaserColour::red;
    if (name == "green") return LaserColour::green;
    return std::nullopt;
}

namespace {
// Light of no hue taken out (what projected white adds, under a dot or around it): what is
// left is the hue.
cv::Vec3f hue_of(const cv::Vec3f& rgb) {
    const float grey = std::min({rgb[0], rgb[1], rgb[2]});
    return rgb - cv::Vec3f(grey, grey, grey);
}
} // namespace

LaserColour LaserColours::nearest(const cv::Vec3f& rise) const {
    // The cosine of the angle between hues: the larger, the nearer.
    const cv::Vec3f hue = hue_of(rise);
    const auto cosine = [&](const cv::Vec3f& d) {
        const cv::Vec3f h = hue_of(d);
        const double n = cv::norm(h) * cv::norm(hue);
        return n > 0 ? double(hue.dot(h)) / n : -1.0;
    };
    return cosine(green) > cosine(red) ? LaserColour::green : LaserColour::red;
}

namespace {
// A halo whose channels rose by less than this in all (summed over its pixels) is too faint
// to tell a colour by.
constexpr double faint_halo = 200;
} // namespace

ColourSampler::ColourSampler(LaserColour colour, int wanted, int patience)
    : colour_(colour)
    , wanted_(std::max(1, wanted))
    , patience_(std::max(wanted, patience)) {}

bool ColourSampler::add(const std::vector<LaserDot>& dots) {
    if (frames_ >= patience_ || taken_ >= wanted_) return true;
    ++frames_;
    if (dots.size() == 1) {
        const cv::Vec3d halo = dots[0].halo;
        const double n = cv::norm(halo);
        if (halo[0] + halo[1] + halo[2] >= faint_halo && n > 0) {
            sum_ += halo / n;
            ++taken_;
        }
    }
    return frames_ >= patience_ || taken_ >= wanted_;
}

std::optional<cv::Vec3f> ColourSampler::result() const {
    if (taken_ < wanted_) return std::nullopt;
    const double top = std::max({sum_[0], sum_[1], sum_[2]});
    if (top <= 0) return std::nullopt;
    return cv::Vec3f(float(sum_[0] / top), float(sum_[1] / top), float(sum_[2] / top));
}

std::string ColourSampler::state() const {
    const std::string name = colour_name(colour_);
    if (taken_ >= wanted_) return name + ": measured";
    if (frames_ >= patience_)
        return name + ": no single laser dot with a halo in " + std::to_string(frames_) +
               " frames (one in " + std::to_string(taken_) +
               "); point one laser at the table and try again";
    return name + ": " + std::to_string(taken_) + " of " + std::to_string(wanted_) + " frames";
}

std::optional<LaserColours> load_laser_colours(const std::string& path, std::string& error) {
    std::ifstream in(path);
    if (!in) {
        error = path + ": cannot be read";
        return std::nullopt;
    }
    LaserColours out;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        std::istringstream words(line);
        std::string name;
        if (!(words >> name) || name[0] == '#') continue;
        cv::Vec3f rgb;
        std::string tail;
        const auto colour = colour_named(name);
        const bool read = bool(words >> rgb[0] >> rgb[1] >> rgb[2]) && !(words >> tail);
        const bool fine = read && std::isfinite(rgb[0]) && std::isfinite(rgb[1]) &&
                          std::isfinite(rgb[2]) && rgb[0] >= 0 && rgb[1] >= 0 && rgb[2] >= 0 &&
                          rgb[0] + rgb[1] + rgb[2] > 0;
        if (!colour || !fine) {
            error = path + ":" + std::to_string(number) +
                    ": a laser colour is red|green R G B (three numbers from 0 up, not all 0), "
                    "not '" +
                    line + "'";
            return std::nullopt;
        }
        out.of(*colour) = rgb;
    }
    return out;
}

bool save_laser_colours(const LaserColours& colours, const std::string& path, std::string& error) {
    const std::string temp = path + ".new";
    {
        std::ofstream out(temp);
        out << "# What each laser colour adds to the camera's red, green and blue (a direction),\n"
               "# measured by bubblectl laser calibrate red|green.\n";
        for (LaserColour c : {LaserColour::red, LaserColour::green}) {
            const cv::Vec3f& d = colours.of(c);
            char row[96];
            std::snprintf(row, sizeof row, "%s %.4f %.4f %.4f\n", colour_name(c), double(d[0]),
                          double(d[1]), double(d[2]));
            out << row;
        }
        out.flush();
        if (!out) {
            error = temp + ": cannot be written";
            return false;
        }
    }
    if (std::rename(temp.c_str(), path.c_str()) != 0) {
        std::remove(temp.c_str());
        error = path + ": cannot be replaced";
        return false;
    }
    return true;
}

} // namespace bubbles::sensing
