// What the control protocol says of a bubble: the JSON entry `bubblectl list` prints and
// operations answer with (its content, pose, geometry, warp parameters and popups).
#pragma once

#include "warp/geometry.hpp"

#include <nlohmann/json.hpp>

namespace bubbles {

class Server;
class Bubble;

// Points as JSON: [[x, y], ...].
nlohmann::json points_json(const warp::Polygon& points);
nlohmann::json bubble_json(const Server& server, const Bubble& bubble);

} // namespace bubbles
