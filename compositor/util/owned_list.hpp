// Objects that live as long as a wlroots object does: each is added when the wlroots object
// appears and destroyed when its destroy signal fires (a shell's toplevels and X windows).
// Iterating gives the objects in the order they came.
#pragma once

#include "listener.hpp"

#include <list>
#include <memory>

namespace bubbles {

template <class T> class OwnedList {
public:
    OwnedList() = default;
    OwnedList(const OwnedList&) = delete;
    OwnedList& operator=(const OwnedList&) = delete;
    ~OwnedList() { clear(); }

    // Keeps the object until `destroyed` fires.
    T& add(std::unique_ptr<T> item, wl_signal* destroyed) {
        T* kept = item.get();
        items_.push_back(std::move(item));
        listeners_.push_back(std::make_unique<Listener>());
        Listener* l = listeners_.back().get();
        l->connect(destroyed, [this, kept, l](void*) {
            // The object is off the list before it is destroyed (its destructor may walk the
            // list); this listener goes last, and nothing of the handler is used after that.
            items_.remove_if([kept](const auto& x) { return x.get() == kept; });
            listeners_.remove_if([l](const auto& x) { return x.get() == l; });
        });
        return *kept;
    }
    // Every object goes, the signals disconnected first; each is off the list before it is
    // destroyed, as when its own signal fires.
    void clear() {
        listeners_.clear();
        while (!items_.empty()) {
            std::unique_ptr<T> item = std::move(items_.front());
            items_.pop_front();
        }
    }

    auto begin() const { return items_.begin(); }
    auto end() const { return items_.end(); }
    bool empty() const { return items_.empty(); }
    size_t size() const { return items_.size(); }

private:
    std::list<std::unique_ptr<T>> items_;
    std::list<std::unique_ptr<Listener>> listeners_;
};

} // namespace bubbles
