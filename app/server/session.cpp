// A client's session: the hello, then a loop that takes what the client sent, keeps the
// newest valid scene and renders it, sending each level's dirty rectangle as it finishes.
#include "session.h"

#include <chrono>

#include <poll.h>
#include <sys/socket.h>

#include "app/render_stats_json.h"
#include "client_inbox.h"
#include "render_timing.h"
#include "core/scene/scene_validation.h"
#include "core/scene_file/scene_json.h"
#include "core/util/escaped_text.h"
#include "ui/remote/file_messages.h"
#include "ui/remote/image_patch.h"
#include "ui/remote/query_messages.h"

namespace vs::server {

using nlohmann::json;

json volume_json(const VolumeSummary& v) {
    return {{"name", escape_invalid_utf8(v.name)},
            {"dims", {v.dims.x, v.dims.y, v.dims.z}},
            {"spacing", {v.spacing.x, v.spacing.y, v.spacing.z}},
            {"range", {v.range.min, v.range.max}},
            {"histogram", v.histogram}};
}

void refuse(int fd, const std::string& message) {
    try {
        write_frame(fd, {{"type", "error"}, {"message", message}});
    } catch (const ConnectionClosed&) {
    }
    ::shutdown(fd, SHUT_WR);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(1);
    char junk[4096];
    for (;;) {
        const auto left =
            std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
        pollfd p{fd, POLLIN, 0};
        if (left <= 0 || ::poll(&p, 1, int(left)) <= 0 || ::recv(fd, junk, sizeof junk, 0) <= 0) break;
    }
}

namespace {

// A message the client got wrong: it gets an error frame, and the session goes on.
struct Refused {
    std::string message;
};

// A message that ends the session: the client gets `message` (if any) and is closed.
struct Ended {
    std::string message;
};

struct Hello {
    PixelFormat format = PixelFormat::float_rgb;
    int protocol = kProtocolVersion;
};

Hello check_hello(const Frame& f, const SessionRules& rules) {
    const json& h = f.header;
    if (h["type"] != "hello") throw Ended{"the first frame must be a hello, not \"" + h["type"].get<std::string>() + "\""};
    const json protocol = h.value("protocol", json());
    if (!protocol.is_number_integer() || protocol.get<int>() < kOldestProtocolVersion ||
        protocol.get<int>() > kProtocolVersion)
        throw Ended{"this server speaks protocol " + std::to_string(kOldestProtocolVersion) + " to " +
                    std::to_string(kProtocolVersion) + "; the hello asked for " +
                    (h.contains("protocol") ? protocol.dump() : std::string("none"))};
    if (!rules.token.empty()) {
        const json token = h.value("token", json());
        if (!token.is_string() || token.get<std::string>() != rules.token)
            throw Ended{"the token is wrong: this server needs the one it was started with (--token)"};
    }
    Hello hello;
    hello.protocol = protocol.get<int>();
    const json format = h.value("pixels", json("f32"));
    const auto parsed = format.is_string() ? parse_pixel_format(format.get<std::string>()) : std::nullopt;
    if (!parsed) throw Ended{"hello \"pixels\" must be \"f32\" or \"srgb8\", not " + format.dump()};
    hello.format = *parsed;
    return hello;
}

class Session {
public:
    Session(int fd, RenderBackend& backend, const OpenedScene& opened, const Log& log, const Hello& hello,
            const ServedFiles* files, CancelToken& cancel)
        : fd_(fd), backend_(backend), opened_(opened), log_(log), format_(hello.format), protocol_(hello.protocol),
          files_(files), cancel_(cancel), scene_json_(opened.json), scene_(opened.scene) {}

    // Runs until the client is done; throws Ended when the session must close with a message.
    void run(ClientInbox& inbox) {
        inbox_ = &inbox;
        for (;;) {
            if (!pending_ && completion_due_) {
                // Idle after a final image: the cache is completed once nothing came for a while.
                if (std::optional<Inbound> in = inbox.next_within(kIdleCompletionDelayMs)) take_inbound(std::move(*in));
                else complete_cache(inbox);
                continue;
            }
            take_messages(inbox, /*wait=*/!pending_);
            if (!pending_) continue;
            if (!inbox.start_render()) continue;  // something newer is queued: read it first
            render_current();
        }
    }

private:
    void send(json header, const std::vector<std::uint8_t>& payload = {}) { write_frame(fd_, std::move(header), payload); }

    void take_messages(ClientInbox& inbox, bool wait) {
        for (bool first = true;; first = false) {
            std::optional<Inbound> in = inbox.next(wait && first);
            if (!in) return;
            take_inbound(std::move(*in));
        }
    }

    void take_inbound(Inbound in) {
        if (in.kind == Inbound::closed) throw Ended{};
        if (in.kind == Inbound::invalid) throw Ended{in.problem};
        take(in.message);
    }

    // The idle-time completion of the cache (core/README.md, Completed while idle): any message
    // cancels it at the next row of rays; a cancelled one is taken up again once the client is
    // idle again (what it sampled stays), a finished one is reported by a `completed` frame.
    void complete_cache(ClientInbox& inbox) {
        if (!inbox.start_completion()) return;  // something came meanwhile: read it first
        log_("completing the cache of version " + std::to_string(version_));
        IdleCompletion done;
        try {
            done = backend_.complete_cache(scene_, cancel_);
        } catch (const std::exception& e) {
            // The cache stays as the render left it, which is still valid.
            log_(std::string("idle completion of the cache failed: ") + e.what());
            completion_due_ = false;
        }
        inbox.end_completion();
        if (!cancel_.cancelled()) completion_due_ = false;
        else if (!done.completed) log_("completion of version " + std::to_string(version_) + " gave way to the client");
        if (!done.completed) return;
        completion_due_ = false;
        log_("cache of version " + std::to_string(version_) + " completed: " + std::to_string(done.samples) + " samples");
        // A protocol 1 client knows no completed frame.
        if (protocol_ >= 2)
            send({{"type", "completed"},
                  {"version", version_},
                  {"ms", done.ms},
                  {"samples", done.samples},
                  {"cache_bytes", done.cache_bytes}});
    }

    void take(const Frame& f) {
        const std::string type = f.header["type"].get<std::string>();
        if (!f.payload.empty()) throw Ended{"a client's \"" + type + "\" frame must carry no payload"};
        if (type == "scene" || type == "edit") {
            const int version = ++received_;
            try {
                accept(type == "scene" ? whole_scene(f.header) : edited_scene(f.header), version);
            } catch (const Refused& r) {
                send({{"type", "error"}, {"version", version}, {"message", r.message}});
            }
        } else if (is_query(type)) {
            answer(f.header);
        } else if (type == "bye") {
            throw Ended{};
        } else {
            throw Ended{"unknown frame type \"" + type +
                        "\" (expected scene, edit, volume_info, slice, probe, pick, volume_facts, focus_maps, "
                        "list_files, read_scene or bye)"};
        }
    }

    // A question about the volume, answered with the session's current scene; one the client
    // got wrong, or the backend could not answer, gets error {id, message} and the session goes on.
    void answer(const json& h) {
        const std::string type = h["type"].get<std::string>();
        const json id = h.value("id", json());
        try {
            if (type == "volume_info") {
                send({{"type", "volume_info"}, {"volume", volume_json(backend_.volume())}});
            } else if (type == "slice") {
                EncodedSlice e = encode_slice(backend_.slice(parse_slice_request(h)));
                json out = {{"type", "slice"}, {"id", id}};
                out.update(e.fields);
                send(std::move(out), e.payload);
            } else if (type == "probe") {
                json out = probe_answer_json(backend_.probe(parse_probe_request(h)));
                out.update({{"type", "probe"}, {"id", id}});
                send(std::move(out));
            } else if (type == "pick") {
                json out = pick_answer_json(backend_.pick(scene_, parse_pick_request(h)));
                out.update({{"type", "pick"}, {"id", id}, {"version", version_}});
                send(std::move(out));
            } else if (type == "focus_maps") {
                const FocusRequest r = parse_focus_request(h);
                json out = focus_answer_json(scene_, r, backend_.focus_maps(r));
                out.update({{"type", "focus_maps"}, {"id", id}});
                send(std::move(out));
            } else if (type == "volume_facts") {
                send({{"type", "volume_facts"}, {"id", id}, {"volume", description_json(backend_.describe(scene_.volume.units))}});
            } else if (type == "list_files") {
                json out = folder_answer_json(served_files().list(parse_files_request(h)));
                out.update({{"type", "list_files"}, {"id", id}});
                send(std::move(out));
            } else if (type == "read_scene") {
                const std::string path = served_files().resolve(parse_read_scene_request(h));
                send({{"type", "read_scene"}, {"id", id}, {"path", path}, {"scene", served_scene(path)}});
            }
        } catch (const ConnectionClosed&) {
            throw;
        } catch (const std::exception& e) {
            send({{"type", "error"}, {"id", id}, {"message", type + " refused: " + e.what()}});
        }
    }

    const ServedFiles& served_files() const {
        if (!files_) throw std::runtime_error("this server shows no files");
        return *files_;
    }

    // A scene file below the served root, read as the server reads its own (relative paths
    // against the file's folder), checked, and shown only when it shows the server's volume.
    json served_scene(const std::string& path) const {
        Scene scene = load_scene_file(path);
        validate_scene(scene);
        if (!same_voxels(scene.volume, opened_.scene.volume))
            throw std::runtime_error(one_line(path) + " shows another volume (" + one_line(scene.volume.path) +
                                     ") than the one this server holds (" + backend_.volume().name +
                                     "): a server holds one volume, start one on that scene to explore it");
        return scene_to_json(scene);
    }

    // Questions that came during a render are answered between its levels, unless something
    // sent before them (a newer scene) waits: they must see what it makes.
    void answer_waiting_queries() {
        if (!inbox_ || !backend_.answers_between_levels()) return;
        const auto start = SteadyClock::now();
        while (std::optional<Frame> q = inbox_->next_query()) answer(q->header);
        timing_.questions_ms += ms_since(start);
    }

    json whole_scene(const json& h) const {
        if (!h.contains("scene") || !h["scene"].is_object()) throw Refused{"a scene frame needs \"scene\": {...}"};
        json s = h["scene"];
        // A scene that names no volume renders the one the server holds.
        if (!s.contains("volume")) s["volume"] = opened_.json["volume"];
        return s;
    }

    json edited_scene(const json& h) const {
        if (!h.contains("set")) throw Refused{"an edit frame needs \"set\": {\"key.path\": value, ...}"};
        json s = scene_json_;
        try {
            apply_overrides(s, h["set"]);
        } catch (const std::exception& e) {
            throw Refused{std::string("edit refused: ") + e.what()};
        }
        return s;
    }

    // Takes `candidate` as the current scene if it is valid and shows the server's volume.
    void accept(const json& candidate, int version) {
        Scene scene;
        try {
            scene = scene_from_json(candidate, opened_.base_dir);
            validate_scene(scene);
        } catch (const std::exception& e) {
            throw Refused{std::string("refused: ") + e.what() + "; the previous scene stays"};
        }
        if (!same_voxels(scene.volume, opened_.scene.volume))
            throw Refused{"refused: scene key \"volume\" must name the volume this server holds (" +
                          backend_.volume().name + "); the previous scene stays"};
        scene_json_ = candidate;
        scene_ = std::move(scene);
        version_ = version;
        pending_ = true;
        completion_due_ = false;
    }

    void send_patch(const Image& image, const Rect& rect, int stride) {
        const auto start = SteadyClock::now();
        EncodedPatch p = encode_patch(image, rect, format_);
        timing_.encoding_ms += ms_since(start);
        timing_.payload_bytes += p.payload.size();
        timing_.raw_bytes += p.fields.value("raw_bytes", std::uint64_t(0));
        ++timing_.patches;
        json h = {{"type", "image"}, {"version", version_}, {"stride", stride}};
        h.update(p.fields);
        const auto sending = SteadyClock::now();
        send(std::move(h), p.payload);
        timing_.sending_ms += ms_since(sending);
        sent_level_ = true;
    }

    // The client's picture follows the renderer's only from the dirty rectangles on: a new
    // client, a new size or a render abandoned after some levels get whole images.
    Rect rect_to_send(const Image& image, const Rect& dirty) const {
        const bool in_step = synced_ && image.width == sent_width_ && image.height == sent_height_;
        return in_step ? dirty : image.bounds();
    }

    void render_current() {
        sent_level_ = false;
        const auto on_level = [this](const Image& image, const LevelReport& level) {
            answer_waiting_queries();
            const Rect r = rect_to_send(image, level.dirty);
            if (r.empty()) return;
            send_patch(image, r, level.stride);
            synced_ = true;
            sent_width_ = image.width;
            sent_height_ = image.height;
        };
        RenderResult result;
        timing_ = SessionTiming{};
        try {
            result = backend_.render(scene_, cancel_, on_level);
            timing_.render_call_ms = ms_since(timing_.start);
            timing_.inside_call_ms = timing_.own_ms();
        } catch (const RenderCancelled&) {
            if (sent_level_) synced_ = false;  // the client holds part of an abandoned picture
            log_("render of version " + std::to_string(version_) + " cancelled");
            send({{"type", "cancelled"}, {"version", version_}});
            return;  // still pending: the loop reads what cancelled it, then renders the newest
        } catch (const ConnectionClosed&) {
            throw;
        } catch (const std::exception& e) {
            pending_ = false;
            if (sent_level_) synced_ = false;
            send({{"type", "error"}, {"version", version_}, {"message", std::string("render failed: ") + e.what()}});
            return;
        }
        pending_ = false;
        // An unchanged frame paints no level; a client that lacks the picture gets it whole.
        const Rect r = rect_to_send(result.image, Rect{});
        if (!r.empty()) on_level(result.image, LevelReport{1, result.stats.ms, r});
        json stats = stats_json(result.stats, "");
        stats.erase("out");
        backend_.add_render_stats(stats);
        stats["timing"] = timing_json(timing_, stats);
        send({{"type", "done"}, {"version", version_}, {"path", to_string(result.stats.path)}, {"stats", stats}});
        // As the explorer's worker: a scene that asks for it, rendered with the cache (a camera
        // drag's frames are not), is completed once the client is idle.
        completion_due_ = scene_.sampling.complete_when_idle && scene_.render.cache && !scene_.render.reference;
    }

    int fd_;
    RenderBackend& backend_;
    const OpenedScene& opened_;
    const Log& log_;
    PixelFormat format_;
    int protocol_;
    const ServedFiles* files_;
    ClientInbox* inbox_ = nullptr;
    CancelToken& cancel_;  // fired by the client's reader when a newer message arrives
    json scene_json_;
    Scene scene_;
    int received_ = 0;   // scene and edit frames so far: the nth carries version n
    int version_ = 0;    // the version of the current scene (0: the server's own)
    bool pending_ = false;
    bool completion_due_ = false;  // the final image's cache waits to be completed while idle
    bool synced_ = false;
    bool sent_level_ = false;
    int sent_width_ = 0, sent_height_ = 0;
    SessionTiming timing_;  // of the render in hand
};

// What this server answers beyond protocol 2's first questions (file_messages.h): a client
// asks only for what the welcome lists, so old and new ends meet without a new protocol number.
json features(const SessionRules& rules) {
    json f = json::array({kCompletedFeature});
    if (rules.files) {
        f.push_back(kListFilesFeature);
        f.push_back(kReadSceneFeature);
    }
    return f;
}

}  // namespace

void serve_client(int fd, RenderBackend& backend, const OpenedScene& opened, const SessionRules& rules,
                  const Log& log) {
    Hello hello;
    try {
        hello = check_hello(read_frame(fd, rules.limits, rules.hello_timeout_ms), rules);
        write_frame(fd, {{"type", "welcome"},
                         {"protocol", hello.protocol},
                         {"pixels", to_string(hello.format)},
                         {"features", features(rules)},
                         {"volume", volume_json(backend.volume())},
                         {"scene", opened.json}});
    } catch (const Ended& e) {
        log("client refused: " + e.message);
        return refuse(fd, e.message);
    } catch (const FrameError& e) {
        log(std::string("client refused: ") + e.what());
        return refuse(fd, e.what());
    } catch (const std::exception& e) {  // closed, silent past the timeout
        log(std::string("client gone before its hello: ") + e.what());
        return refuse(fd, e.what());
    }
    log("client welcomed");
    CancelToken cancel;
    Session session(fd, backend, opened, log, hello, rules.files, cancel);
    {
        ClientInbox inbox(fd, rules.limits, cancel);
        try {
            session.run(inbox);
        } catch (const Ended& e) {
            if (!e.message.empty()) {
                log("client closed: " + e.message);
                try {
                    write_frame(fd, {{"type", "error"}, {"message", e.message}});
                } catch (const ConnectionClosed&) {
                }
            } else {
                log("client left");
            }
        } catch (const std::exception& e) {
            log(std::string("client lost: ") + e.what());
        }
        ::shutdown(fd, SHUT_WR);
        inbox.wait_for_close(1000);
    }
}

}  // namespace vs::server
