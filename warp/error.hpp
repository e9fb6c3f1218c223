// Errors a user can cause in warp/ are values, not crashes: every operation that can
// refuse its input returns a Result carrying one of these.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace bubbles::warp {

enum class ErrorCode {
    too_few_points,
    zero_area,
    self_intersection,
    non_finite,
    shape_outside_rect,
    bad_rect,
    bad_parameter,
};

struct Error {
    ErrorCode code;
    std::string message;
};

// A small stand-in for C++23's std::expected.
template <class T> class Result {
public:
    Result(T value)
        : state_(std::move(value)) {}
    Result(Error error)
        : state_(std::move(error)) {}

    bool ok() const { return std::holds_alternative<T>(state_); }
    explicit operator bool() const { return ok(); }

    const T& value() const& { return std::get<T>(state_); }
    T& value() & { return std::get<T>(state_); }
    T&& value() && { return std::get<T>(std::move(state_)); }
    const T& operator*() const& { return value(); }
    const T* operator->() const { return &value(); }

    const Error& error() const { return std::get<Error>(state_); }

private:
    std::variant<T, Error> state_;
};

} // namespace bubbles::warp
