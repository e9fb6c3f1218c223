#include "output.hpp"

#include "compositor/input/input_method_relay.hpp"

#include "compositor/input/laser_pointers.hpp"
#include "compositor/input/seat.hpp"
#include "compositor/interact/interaction.hpp"
#include "compositor/render/occlusion.hpp"
#include "compositor/render/surface_blit.hpp"
#include "compositor/security/session_lock.hpp"
#include "compositor/sensing/sensing_feed.hpp"
#include "compositor/server.hpp"
#include "compositor/shell/layer_shell.hpp"

#include <chrono>
#include <ctime>
#include <drm_fourcc.h>
#include <opencv2/core.hpp>

namespace bubbles {

Output::Output(Server& server, wlr_output* output)
    : wlr(output)
    , server_(server)
    , damage_(wlr_output_damage_create(output)) {
    frame_.connect(&damage_->events.frame, [this](void*) { render(); });
    mode_.connect(&wlr->events.mode, [this](void*) { damage_whole(); });
    destroy_.connect(&wlr->events.destroy, [this](void*) { server_.remove_output(*this); });
    commit_.connect(&wlr->events.commit, [this](void* data) {
        const uint32_t committed = static_cast<wlr_output_event_commit*>(data)->committed;
        if (committed & WLR_OUTPUT_STATE_SCALE) server_.seat->output_scale(wlr->scale);
        // Lit again (by output power, output management or a reload): what it shows may
        // have changed all the while it was dark.
        if ((committed & WLR_OUTPUT_STATE_ENABLED) && wlr->enabled && !blanked_) {
            powered_off_ = false;
            damage_whole();
        }
    });
    server_.seat->output_scale(wlr->scale);
}

Output::~Output() {
    frame_.disconnect();
    // The damage helper is the output's; it goes with it.
}

warp::Similarity Output::table_to_output() const {
    wlr_box box{};
    if (const wlr_box* b_ = wlr_output_layout_get_box(server_.output_layout, wlr)) box = *b_;
    warp::Similarity m;
    m.scale = wlr->scale;
    m.translation = {-box.x * wlr->scale, -box.y * wlr->scale};
    return m;
}

warp::Affine Output::table_to_buffer() const {
    // The transformed space goes into the buffer the way wlroots takes damage there: by the
    // inverse transform (wlr_box_transform). That is affine; its images of the origin and of
    // the two far corners give it exactly, flipped or not.
    int w = 0, h = 0;
    wlr_output_transformed_resolution(wlr, &w, &h);
    const wl_output_transform to_buffer = wlr_output_transform_invert(wlr->transform);
    const auto image = [&](int x, int y) {
        const wlr_box point{x, y, 0, 0};
        wlr_box out{};
        wlr_box_transform(&out, &point, to_buffer, w, h);
        return warp::Vec2(out.x, out.y);
    };
    const warp::Vec2 origin = image(0, 0);
    Eigen::Matrix2d linear;
    linear.col(0) = (image(w, 0) - origin) / std::max(w, 1);
    linear.col(1) = (image(0, h) - origin) / std::max(h, 1);
    return warp::Affine(linear, origin).compose(table_to_output());
}

void Output::damage_whole() {
    wlr_output_damage_add_whole(damage_);
}

void Output::damage_table(const warp::Rect& t) {
    const warp::Similarity m = table_to_output();
    const warp::Vec2 a = m.apply({t.x0, t.y0}), b = m.apply({t.x1, t.y1});
    wlr_box box{static_cast<int>(std::floor(a.x())) - 1, static_cast<int>(std::floor(a.y())) - 1,
                static_cast<int>(std::ceil(b.x() - a.x())) + 3,
                static_cast<int>(std::ceil(b.y() - a.y())) + 3};
    wlr_output_damage_add_box(damage_, &box);
}

void Output::damage_content(const Bubble& bubble, const warp::Rect& content_rect) {
    const render::PixelBox p = render::damage_through_warp(
        bubble.warp().mesh, table_to_output().compose(bubble.content_to_table()), content_rect);
    if (p.empty()) return;
    wlr_box box{p.x0, p.y0, p.x1 - p.x0, p.y1 - p.y0};
    wlr_output_damage_add_box(damage_, &box);
}

void Output::repaint_full(unsigned frames) {
    full_frames_ = frames;
    stats_ = {};
    damage_whole();
}

namespace {

double thread_cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

} // namespace

bool Output::covers_its_content(const Bubble& bubble, wlr_surface* surface) const {
    wlr_texture* tex = surface ? wlr_surface_get_texture(surface) : nullptr;
    if (!tex) return false;
    const wlr_box geo = bubble.content().geometry();
    if (geo.x < 0 || geo.y < 0 || geo.x + geo.width > surface->current.width ||
        geo.y + geo.height > surface->current.height)
        return false;
    return surface_is_opaque(surface, tex);
}

bool Output::surface_is_opaque(wlr_surface* surface, wlr_texture* tex) const {
    pixman_box32_t whole{0, 0, surface->current.width, surface->current.height};
    return server_.painter->opaque_format(tex) ||
           pixman_region32_contains_rectangle(&surface->opaque_region, &whole) == PIXMAN_REGION_IN;
}

const Output::PlacedBubble& Output::placed(size_t k, const Bubble& bubble,
                                           const warp::Affine& table_to_out) {
    // Slots follow the stacking order, so a raise moves bubbles between them; a slot is
    // rebuilt when it holds another bubble or an older state of this one.
    PlacedBubble& p = placed_[k];
    const bool same_place = p.table_to_output == table_to_out;
    if (p.id != bubble.id() || p.generation != bubble.generation() || !same_place) {
        p.id = bubble.id();
        p.generation = bubble.generation();
        p.table_to_output = table_to_out;
        p.mesh.build(bubble.warp().mesh, table_to_out.compose(bubble.content_to_table()),
                     bubble.geometry().focus_offset);
        p.solid = render::solid_box(p.mesh);
        p.inscribed = render::inscribed_box(p.mesh, {0, 0, wlr->width, wlr->height});
    }
    return p;
}

// Bubbles back to front, each limited to the damage that no opaque bubble above it hides:
// the undistorted inside of an opaque bubble's S is copied over whatever lies beneath, so
// what lies beneath need not be drawn (in a heap of overlapping bubbles, most of the work).
void Output::draw_bubbles(const pixman_region32_t& damage) {
    const auto& bubbles = server_.bubbles();
    const size_t n = bubbles.size();
    if (placed_.size() < n) placed_.resize(n);
    std::vector<pixman_region32_t> clips(n);
    pixman_region32_t hidden;
    pixman_region32_init(&hidden);
    const warp::Affine table_to_out = table_to_buffer();
    for (size_t k = n; k-- > 0;) {
        pixman_region32_init(&clips[k]);
        const Bubble& bubble = *bubbles[k];
        if (!bubble.has_warp()) continue;
        const PlacedBubble& p = placed(k, bubble, table_to_out);
        const render::DrawMesh& mesh = p.mesh;
        pixman_region32_intersect_rect(
            &clips[k], &damage, mesh.bounds.x0, mesh.bounds.y0,
            static_cast<unsigned>(std::max(0, mesh.bounds.x1 - mesh.bounds.x0)),
            static_cast<unsigned>(std::max(0, mesh.bounds.y1 - mesh.bounds.y0)));
        pixman_region32_subtract(&clips[k], &clips[k], &hidden);
        const bool own_opaque = bubble.content().own_texture() && bubble.content().opaque();
        if (own_opaque || covers_its_content(bubble, bubble.content().surface())) {
            for (const render::PixelBox& solid : {p.solid, p.inscribed})
                if (!solid.empty())
                    pixman_region32_union_rect(&hidden, &hidden, solid.x0, solid.y0,
                                               static_cast<unsigned>(solid.x1 - solid.x0),
                                               static_cast<unsigned>(solid.y1 - solid.y0));
        }
    }
    pixman_region32_fini(&hidden);
    for (size_t k = 0; k < n; ++k) {
        if (pixman_region32_not_empty(&clips[k])) {
            textures_.clear();
            bubbles[k]->content().for_each_surface([&](wlr_surface* s, double x, double y) {
                wlr_texture* tex = wlr_surface_get_texture(s);
                if (!tex) return;
                textures_.push_back({tex, x, y, double(s->current.width), double(s->current.height),
                                     surface_is_opaque(s, tex)});
            });
            if (wlr_texture* own = bubbles[k]->content().own_texture()) {
                const auto& g = bubbles[k]->geometry();
                textures_.push_back(
                    {own, 0, 0, g.content_w, g.content_h, bubbles[k]->content().opaque()});
            }
            // Annotations lie over the client's surfaces, in the content's own frame.
            if (Annotations* notes = server_.find_annotations(bubbles[k]->content())) {
                const auto& g = bubbles[k]->geometry();
                if (wlr_texture* tex = notes->texture())
                    textures_.push_back({tex, 0, 0, g.content_w, g.content_h, false});
            }
            server_.painter->draw_bubble(placed_[k].mesh, textures_, clips[k]);
        }
        pixman_region32_fini(&clips[k]);
    }
}

void Output::render_pattern(const timespec& now) {
    wlr_renderer* r = server_.renderer;
    const int w = wlr->width, h = wlr->height;
    wlr_texture* stripes = server_.sensing->pattern_texture(r, w, h);
    wlr_renderer_begin(r, static_cast<uint32_t>(w), static_cast<uint32_t>(h));
    if (stripes) wlr_render_texture(r, stripes, wlr->transform_matrix, 0, 0, 1.0f);
    // What the projector shows now, as a camera would see it lit: read back from the buffer
    // just drawn (the in-process equivalent of a screencopy).
    cv::Mat frame(h, w, CV_8UC4);
    uint32_t flags = 0;
    const bool read = wlr_renderer_read_pixels(
        r, DRM_FORMAT_XRGB8888, &flags, static_cast<uint32_t>(w) * 4, static_cast<uint32_t>(w),
        static_cast<uint32_t>(h), 0, 0, 0, 0, frame.data);
    wlr_renderer_end(r);
    if (read) {
        if (flags & WLR_RENDERER_READ_PIXELS_Y_INVERT) cv::flip(frame, frame, 0);
        server_.sensing->pattern_shown(std::move(frame));
    }
    pixman_region32_t whole;
    pixman_region32_init_rect(&whole, 0, 0, static_cast<unsigned>(w), static_cast<unsigned>(h));
    wlr_output_set_damage(wlr, &whole);
    pixman_region32_fini(&whole);
    if (!wlr_output_commit(wlr)) wlr_log(WLR_DEBUG, "output %s: commit failed", wlr->name);
    // The next frame shows the table again (unless the table is being scanned).
    if (server_.sensing->restores_after_pattern()) damage_whole();
    server_.frame_done(*this, now);
}

bool Output::set_power(bool on) {
    if (on == !powered_off_) return true;
    if (on) {
        if (!blanked_) {
            wlr_output_enable(wlr, true);
            if (!wlr_output_commit(wlr)) return false;
        }
        powered_off_ = blanked_ = false;
        damage_whole();
        return true;
    }
    if (!wlr->enabled) return false; // disabled outright: there is no power to turn off
    wlr_output_enable(wlr, false);
    if (!wlr_output_commit(wlr)) {
        // The headless and nested backends cannot disable an output: it goes black instead.
        wlr_output_rollback(wlr);
        blanked_ = true;
        damage_whole();
    }
    powered_off_ = true;
    return true;
}

void Output::render_blank() {
    // Black wherever anything asks for a frame (damage, a screenshot): nothing else shows.
    bool needs_frame = false;
    pixman_region32_t damage;
    pixman_region32_init(&damage);
    const bool attached = wlr_output_damage_attach_render(damage_, &needs_frame, &damage);
    pixman_region32_fini(&damage);
    if (!attached) return;
    if (!needs_frame) {
        wlr_output_rollback(wlr);
        return;
    }
    wlr_renderer* r = server_.renderer;
    wlr_renderer_begin(r, static_cast<uint32_t>(wlr->width), static_cast<uint32_t>(wlr->height));
    const float black[4] = {0, 0, 0, 1};
    wlr_renderer_clear(r, black);
    wlr_renderer_end(r);
    wlr_output_commit(wlr);
}

void Output::render() {
    if (blanked_) {
        // The apps get no frame callbacks meanwhile, as on a disabled output.
        render_blank();
        return;
    }
    bool needs_frame = false;
    pixman_region32_t damage;
    pixman_region32_init(&damage);
    if (!wlr_output_damage_attach_render(damage_, &needs_frame, &damage)) {
        pixman_region32_fini(&damage);
        return;
    }
    const bool full = full_frames_ > 0;
    // The damage is in the output's transformed space; what draws into the buffer (the
    // scissors, the painters) takes it in buffer pixels.
    int transformed_w = 0, transformed_h = 0;
    wlr_output_transformed_resolution(wlr, &transformed_w, &transformed_h);
    if (full) {
        --full_frames_;
        needs_frame = true;
        pixman_region32_union_rect(&damage, &damage, 0, 0, static_cast<unsigned>(transformed_w),
                                   static_cast<unsigned>(transformed_h));
    }
    timespec now{};
    clock_gettime(CLOCK_MONOTONIC, &now);
    // A pattern frame for the camera, on the output that shows the table's origin.
    const bool shows_patterns = server_.sensing && &*server_.outputs.front() == this;
    if (needs_frame && shows_patterns && server_.sensing->pattern_due()) {
        pixman_region32_fini(&damage);
        render_pattern(now);
        return;
    }
    // While scanning, a bubble that moves must not be drawn over the stripes the camera is
    // taking: the frame keeps them (the table is drawn whole when scanning ends).
    if (!needs_frame || (shows_patterns && server_.sensing->holds_pattern())) {
        pixman_region32_fini(&damage);
        wlr_output_rollback(wlr);
        server_.frame_done(*this, now);
        return;
    }
    // Annotation layers and contents' own pixels are (re)made before rendering starts.
    for (const auto& bubble : server_.bubbles()) bubble->content().prepare(server_.renderer);
    server_.lasers->prepare();
    server_.interaction->prepare();
    for (const auto& bubble : server_.bubbles())
        if (Annotations* notes = server_.find_annotations(bubble->content());
            notes && bubble->has_warp())
            notes->prepare(server_.renderer, static_cast<int>(bubble->geometry().content_w),
                           static_cast<int>(bubble->geometry().content_h));
    const auto t0 = std::chrono::steady_clock::now();
    const double cpu0 = thread_cpu_ms();
    wlr_renderer* r = server_.renderer;
    wlr_renderer_begin(r, static_cast<uint32_t>(wlr->width), static_cast<uint32_t>(wlr->height));
    server_.painter->begin_frame(wlr);

    // Locked, the output shows the locker's surface for it, or the lock colour, and nothing
    // of the session.
    const bool locked = server_.session_lock->locked();
    const uint32_t bg = locked ? server_.config.lock_colour : server_.config.background;
    const float background[4] = {((bg >> 16) & 0xff) / 255.0f, ((bg >> 8) & 0xff) / 255.0f,
                                 (bg & 0xff) / 255.0f, 1.0f};
    pixman_region32_t buffer_damage;
    pixman_region32_init(&buffer_damage);
    wlr_region_transform(&buffer_damage, &damage, wlr_output_transform_invert(wlr->transform),
                         transformed_w, transformed_h);
    int n = 0;
    const pixman_box32_t* rects = pixman_region32_rectangles(&buffer_damage, &n);
    for (int i = 0; i < n; ++i) {
        wlr_box box{rects[i].x1, rects[i].y1, rects[i].x2 - rects[i].x1, rects[i].y2 - rects[i].y1};
        wlr_renderer_scissor(r, &box);
        wlr_renderer_clear(r, background);
    }
    wlr_renderer_scissor(r, nullptr);
    if (locked)
        draw_lock(buffer_damage);
    else
        draw_session(buffer_damage);
    pixman_region32_fini(&buffer_damage);
    // wlroots takes the cursors' damage in the transformed space.
    wlr_output_render_software_cursors(wlr, &damage);
    server_.painter->end_frame();
    wlr_renderer_end(r);

    pixman_region32_t frame_damage;
    pixman_region32_init(&frame_damage);
    if (full)
        pixman_region32_union_rect(&frame_damage, &frame_damage, 0, 0,
                                   static_cast<unsigned>(wlr->width),
                                   static_cast<unsigned>(wlr->height));
    else
        wlr_region_transform(&frame_damage, &damage_->current,
                             wlr_output_transform_invert(wlr->transform), transformed_w,
                             transformed_h);
    wlr_output_set_damage(wlr, &frame_damage);
    pixman_region32_fini(&frame_damage);
    pixman_region32_fini(&damage);

    server_.surfaces_sampled(*this);
    if (!wlr_output_commit(wlr)) wlr_log(WLR_DEBUG, "output %s: commit failed", wlr->name);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = thread_cpu_ms() - cpu0;
    ++stats_.frames;
    stats_.last_ms = ms;
    stats_.total_ms += ms;
    stats_.last_cpu_ms = cpu;
    stats_.total_cpu_ms += cpu;
    if (full_frames_ > 0) damage_whole();
    server_.frame_done(*this, now);
}

void Output::draw_session(const pixman_region32_t& damage) {
    wlr_renderer* r = server_.renderer;
    server_.layer_shell->render(*this, LayerShell::Band::below, damage);

    draw_bubbles(damage);

    // The drag icon at the pointer, an input method's candidate windows under the text
    // cursor, and the windows' popups: upright and unwarped.
    const warp::Similarity to_output = table_to_output();
    const auto draw_unwarped = [&](wlr_surface* surface, const warp::Vec2& table_at) {
        render::SurfaceBlit blit{r, wlr, to_output.apply(table_at), to_output.scale, &damage};
        wlr_surface_for_each_surface(surface, &render::SurfaceBlit::draw, &blit);
    };
    // Popups lie over every bubble (a menu is above its window, and its window is in front
    // once clicked), below the panels above.
    for (const auto& bubble : server_.bubbles())
        for (const PlacedPopup& p : server_.popups_of(*bubble)) {
            render::SurfaceBlit blit{r, wlr, to_output.apply({p.table.x0, p.table.y0}),
                                     to_output.scale, &damage};
            render::SurfaceBlit::draw(p.surface, 0, 0, &blit);
        }
    server_.layer_shell->render(*this, LayerShell::Band::above, damage);
    if (wlr_drag_icon* icon = server_.seat->drag_icon(); icon && icon->mapped)
        draw_unwarped(icon->surface, server_.seat->drag_icon_origin());
    server_.seat->input_method().for_each_popup(draw_unwarped);
    server_.interaction->render(*this, damage);
    server_.lasers->render(*this, damage);
}

void Output::draw_lock(const pixman_region32_t& damage) {
    wlr_surface* surface = server_.session_lock->surface_on(wlr);
    if (!surface) return;
    const wlr_box* box = wlr_output_layout_get_box(server_.output_layout, wlr);
    if (!box) return;
    const warp::Similarity to_output = table_to_output();
    render::SurfaceBlit blit{server_.renderer, wlr,
                             to_output.apply({double(box->x), double(box->y)}), to_output.scale,
                             &damage};
    wlr_surface_for_each_surface(surface, &render::SurfaceBlit::draw, &blit);
}

} // namespace bubbles
