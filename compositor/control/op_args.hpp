// The arguments of one control operation document ({"op": ..., arguments}), checked as
// they are read: the first bad one is kept as the error, and later reads give defaults,
// so an operation reads all its arguments first and runs only when none was bad.
#pragma once

#include "compositor/ops/operations.hpp"
#include "warp/geometry.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace bubbles {

class OpArgs {
public:
    explicit OpArgs(const nlohmann::json& doc)
        : doc_(doc) {}
    uint32_t id() {
        const auto it = doc_.find("id");
        if (it == doc_.end() || !it->is_number_unsigned() || it->get<uint64_t>() > 0xffffffffu) {
            fail("'id' must be a bubble id");
            return 0;
        }
        return it->get<uint32_t>();
    }
    double number(const char* key, std::optional<double> fallback = std::nullopt) {
        const auto it = doc_.find(key);
        if (it == doc_.end()) {
            if (!fallback) fail(std::string("'") + key + "' is missing");
            return fallback.value_or(0);
        }
        if (!it->is_number()) {
            fail(std::string("'") + key + "' must be a number");
            return 0;
        }
        return it->get<double>();
    }
    std::string word(const char* key) {
        const auto it = doc_.find(key);
        if (it == doc_.end() || !it->is_string()) {
            fail(std::string("'") + key + "' must be a string");
            return {};
        }
        return it->get<std::string>();
    }
    warp::Polygon points(const char* key) {
        warp::Polygon out;
        const auto it = doc_.find(key);
        if (it == doc_.end() || !it->is_array()) {
            fail(std::string("'") + key + "' must be an array of [x, y] points");
            return out;
        }
        if (it->size() > max_shape_points) {
            fail("a shape has at most " + std::to_string(max_shape_points) + " points, not " +
                 std::to_string(it->size()));
            return out;
        }
        for (const auto& p : *it) {
            if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) {
                fail(std::string("'") + key + "' must be an array of [x, y] points");
                return {};
            }
            out.push_back({p[0].get<double>(), p[1].get<double>()});
        }
        return out;
    }
    std::vector<uint32_t> ids(const char* key) {
        std::vector<uint32_t> out;
        const auto it = doc_.find(key);
        if (it == doc_.end() || !it->is_array()) {
            fail(std::string("'") + key + "' must be an array of bubble ids");
            return out;
        }
        for (const auto& v : *it) {
            if (!v.is_number_unsigned() || v.get<uint64_t>() > 0xffffffffu) {
                fail(std::string("'") + key + "' must be an array of bubble ids");
                return {};
            }
            out.push_back(v.get<uint32_t>());
        }
        return out;
    }
    const std::string& error() const { return error_; }

private:
    void fail(std::string message) {
        if (error_.empty()) error_ = std::move(message);
    }
    const nlohmann::json& doc_;
    std::string error_;
};

} // namespace bubbles
