// The remote worker's network thread: connect and hello, then a poll() over the socket and a
// wake-up eventfd, sending what the UI queued and posting what the server sends.
#include "remote_worker.h"

#include <algorithm>
#include <cerrno>
#include <charconv>

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include "core/scene_file/scene_json.h"
#include "core/util/elapsed.h"
#include "ui/remote/client.h"
#include "ui/remote/remote_stats.h"

namespace vs::ui {

using nlohmann::json;

namespace {

// A server still busy with the client that just left says so for a moment: try again for this long.
constexpr auto kBusyRetry = std::chrono::seconds(5);
constexpr int kConnectTimeoutMs = 5000;
constexpr int kFrameTimeoutMs = 30000;  // a frame once begun must arrive whole (as the server asks)

const char* question_type(RemoteAnswer::Kind k) {
    switch (k) {
        case RemoteAnswer::slice: return "slice";
        case RemoteAnswer::probe: return "probe";
        case RemoteAnswer::pick:
        case RemoteAnswer::surface_pick: return "pick";
        case RemoteAnswer::surface_probe: return "probe";
        case RemoteAnswer::facts: return "volume_facts";
        case RemoteAnswer::focus: return "focus_maps";
        case RemoteAnswer::files: return "list_files";
        case RemoteAnswer::scene_file: return "read_scene";
    }
    return "?";
}


// A render's stages: the server's from its done stats' timing, this side's from the connection.
LinkStages link_stages(const json& stats, const server::ReceiveTiming& here) {
    const json timing = stats.value("timing", json::object());
    LinkStages s;
    s.server_ms = timing.value("server_ms", 0.0);
    s.handout_ms = timing.value("handout_ms", 0.0);
    s.render_ms = timing.value("render_ms", 0.0);
    s.compositing_ms = timing.value("compositing_ms", 0.0);
    s.encoding_ms = timing.value("encoding_ms", 0.0);
    s.sending_ms = timing.value("sending_ms", 0.0);
    s.transfer_ms = here.transfer_ms;
    s.decoding_ms = here.decoding_ms;
    s.painting_ms = here.painting_ms;
    s.payload_bytes = here.payload_bytes;
    s.patches = here.patches;
    s.ranks = stats.value("ranks", 1);
    // Each rank's peak under mpirun, the one process's otherwise; a figure that does not read is
    // left out (it only informs).
    const auto peak_of = [](const json& j) {
        const json& p = j.contains("peak_rss_bytes") ? j.at("peak_rss_bytes") : json();
        return p.is_number_integer() && p.get<long long>() > 0 ? std::optional<std::uint64_t>(p.get<std::uint64_t>())
                                                               : std::nullopt;
    };
    if (const auto per_rank = stats.find("per_rank"); per_rank != stats.end() && per_rank->is_array()) {
        for (const json& r : *per_rank)
            if (r.is_object())
                if (const auto peak = peak_of(r)) s.peak_rss_bytes.push_back(*peak);
    } else if (const auto peak = peak_of(stats)) {
        s.peak_rss_bytes.push_back(*peak);
    }
    return s;
}

}  // namespace

std::optional<RemoteTarget> parse_remote_target(const std::string& text, std::string& problem) {
    const std::size_t colon = text.rfind(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 == text.size()) {
        problem = "\"" + text + "\" is not HOST:PORT (e.g. 127.0.0.1:7070)";
        return std::nullopt;
    }
    RemoteTarget t;
    t.host = text.substr(0, colon);
    const std::string port = text.substr(colon + 1);
    const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), t.port);
    if (ec != std::errc() || end != port.data() + port.size() || t.port < 1 || t.port > 65535) {
        problem = "\"" + port + "\" in \"" + text + "\" is not a port from 1 to 65535";
        return std::nullopt;
    }
    return t;
}

class RemoteWorker::Connection : public server::Client {
public:
    using server::Client::Client;
};

RemoteWorker::RemoteWorker(RemoteTarget target, server::PixelFormat pixels)
    : target_(std::move(target)), pixels_(pixels), wake_fd_(::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK)),
      thread_([this] { run(); }) {}

RemoteWorker::~RemoteWorker() {
    {
        std::lock_guard lock(mutex_);
        quit_ = true;
    }
    wanted_.notify_all();
    wake();
    thread_.join();
    if (wake_fd_ >= 0) ::close(wake_fd_);
}

void RemoteWorker::wake() {
    const std::uint64_t one = 1;
    if (wake_fd_ < 0) return;
    [[maybe_unused]] const ssize_t n = ::write(wake_fd_, &one, sizeof one);
}

void RemoteWorker::submit(RenderRequest request) {
    {
        std::lock_guard lock(mutex_);
        newest_ = request;
        queued_ = std::move(request);
    }
    wake();
}

std::optional<RenderUpdate> RemoteWorker::take() {
    std::lock_guard lock(mutex_);
    return take_from_mailbox(mailbox_);
}

bool RemoteWorker::idle() const {
    std::lock_guard lock(mutex_);
    return !mailbox_ && !connecting_ && (!connected_ || (!queued_ && !in_flight_));
}

bool RemoteWorker::busy() const {
    std::lock_guard lock(mutex_);
    return connecting_ || (connected_ && (queued_ || in_flight_));
}

WorkerLink RemoteWorker::link() const {
    std::lock_guard lock(mutex_);
    return {true, connected_, target_.text(), problem_, round_trip_ms_, server_ms_, stages_};
}

void RemoteWorker::reconnect() {
    {
        std::lock_guard lock(mutex_);
        if (connected_ || connecting_) return;
        want_connection_ = true;
        connecting_ = true;
    }
    wanted_.notify_all();
}

json RemoteWorker::welcome() const {
    std::lock_guard lock(mutex_);
    return welcome_;
}

bool RemoteWorker::connecting() const {
    std::lock_guard lock(mutex_);
    return connecting_;
}

bool RemoteWorker::offers(const std::string& feature) const {
    std::lock_guard lock(mutex_);
    return server::welcome_offers(welcome_, feature);
}

std::optional<CompletionReport> RemoteWorker::last_completion() const {
    std::lock_guard lock(mutex_);
    return last_completion_;
}

int RemoteWorker::connections() const {
    std::lock_guard lock(mutex_);
    return connections_;
}

std::uint64_t RemoteWorker::ask(RemoteAnswer::Kind kind, json fields) {
    std::uint64_t id;
    {
        std::lock_guard lock(mutex_);
        id = ++next_question_id_;
        if (const auto old = waiting_questions_.find(kind); old != waiting_questions_.end()) kind_of_.erase(old->second.id);
        waiting_questions_[kind] = Question{id, std::move(fields)};
        kind_of_[id] = kind;
    }
    wake();
    return id;
}

std::uint64_t RemoteWorker::ask_slice(const server::SliceRequest& r) { return ask(RemoteAnswer::slice, server::slice_request_json(r)); }
std::uint64_t RemoteWorker::ask_probe(glm::dvec3 world) { return ask(RemoteAnswer::probe, server::probe_request_json(world)); }
std::uint64_t RemoteWorker::ask_pick(const server::PickRequest& r) { return ask(RemoteAnswer::pick, server::pick_request_json(r)); }
std::uint64_t RemoteWorker::ask_facts() { return ask(RemoteAnswer::facts, json::object()); }
std::uint64_t RemoteWorker::ask_focus_maps(const server::FocusRequest& r) {
    return ask(RemoteAnswer::focus, server::focus_request_json(r));
}

std::uint64_t RemoteWorker::ask_files(const server::FilesRequest& r) {
    return ask(RemoteAnswer::files, server::files_request_json(r));
}
std::uint64_t RemoteWorker::ask_scene_file(const std::string& path) {
    return ask(RemoteAnswer::scene_file, server::read_scene_request_json(path));
}

std::vector<RemoteAnswer> RemoteWorker::take_answers() {
    std::lock_guard lock(mutex_);
    return std::exchange(answers_, {});
}

std::vector<RemoteAnswer> RemoteWorker::take_answers_of(std::initializer_list<RemoteAnswer::Kind> kinds) {
    std::lock_guard lock(mutex_);
    std::vector<RemoteAnswer> taken;
    const auto wanted = [&](const RemoteAnswer& a) {
        return std::find(kinds.begin(), kinds.end(), a.kind) != kinds.end();
    };
    for (RemoteAnswer& a : answers_)
        if (wanted(a)) taken.push_back(std::move(a));
    std::erase_if(answers_, wanted);
    return taken;
}

void RemoteWorker::post(RenderUpdate update) {
    std::lock_guard lock(mutex_);
    post_to_mailbox(mailbox_, std::move(update));
}

void RemoteWorker::run() {
    for (;;) {
        {
            std::unique_lock lock(mutex_);
            wanted_.wait(lock, [&] { return quit_ || want_connection_; });
            if (quit_) return;
            want_connection_ = false;
            connecting_ = true;
        }
        std::unique_ptr<Connection> c;
        std::string problem;
        bool welcomed = false;
        const auto start = std::chrono::steady_clock::now();
        for (;;) {
            try {
                c = std::make_unique<Connection>(target_.host, target_.port, kConnectTimeoutMs);
                const json w = c->hello(target_.token, pixels_);
                std::lock_guard lock(mutex_);
                welcome_ = w;
                problem_.clear();
                connected_ = true;
                connecting_ = false;
                ++connections_;
                welcomed = true;
                request_of_.clear();
                in_flight_ = false;
                // Nothing is lost with the connection: the newest scene goes again, and so do
                // the questions that were never answered.
                if (!queued_ && newest_) queued_ = newest_;
                for (auto& [kind, q] : asked_)
                    if (!waiting_questions_.count(kind)) waiting_questions_[kind] = std::move(q);
                asked_.clear();
                break;
            } catch (const server::ServerError& e) {
                problem = std::string("the server refused the connection: ") + e.what();
                const bool busy = std::string(e.what()).find("busy") != std::string::npos;
                if (!busy || std::chrono::steady_clock::now() - start > kBusyRetry) break;
            } catch (const std::exception& e) {
                problem = e.what();
                break;
            }
            c.reset();
            std::unique_lock lock(mutex_);
            if (wanted_.wait_for(lock, std::chrono::milliseconds(100), [&] { return quit_; })) return;
        }
        if (!welcomed) {
            dropped(problem);
            continue;
        }
        try {
            serve(*c);
        } catch (const server::ServerError& e) {
            dropped(std::string("the server closed the connection: ") + e.what());
            continue;
        } catch (const std::exception& e) {
            dropped(std::string("the connection to ") + target_.text() + " was lost: " + e.what());
            continue;
        }
        try {
            c->bye();
        } catch (const std::exception&) {
        }
        return;  // quit
    }
}

void RemoteWorker::dropped(const std::string& problem) {
    {
        std::lock_guard lock(mutex_);
        connected_ = false;
        connecting_ = false;
        in_flight_ = false;
        problem_ = problem;
    }
}

void RemoteWorker::serve(Connection& c) {
    c.set_timeout(kFrameTimeoutMs);
    for (;;) {
        send_waiting(c);
        pollfd p[2] = {{c.fd(), POLLIN, 0}, {wake_fd_, POLLIN, 0}};
        if (::poll(p, 2, -1) < 0) {
            if (errno == EINTR) continue;
            throw std::runtime_error("poll failed");
        }
        if (p[1].revents & POLLIN) {
            std::uint64_t n;
            [[maybe_unused]] const ssize_t got = ::read(wake_fd_, &n, sizeof n);
            std::lock_guard lock(mutex_);
            if (quit_) return;
        }
        if (p[0].revents & (POLLIN | POLLHUP | POLLERR)) {
            server::Frame f = c.receive();
            handle(c, f.header, f.payload);
        }
    }
}

// Sends the queued request and the questions waiting, outside the lock: a slow socket must not
// hold up the UI thread's submit().
void RemoteWorker::send_waiting(Connection& c) {
    std::optional<RenderRequest> request;
    std::vector<std::pair<RemoteAnswer::Kind, Question>> questions;
    {
        std::lock_guard lock(mutex_);
        request = std::exchange(queued_, std::nullopt);
        for (auto it = waiting_questions_.begin(); it != waiting_questions_.end();) {
            if (asked_.count(it->first)) {
                ++it;
                continue;
            }
            asked_[it->first] = it->second;
            questions.emplace_back(it->first, std::move(it->second));
            it = waiting_questions_.erase(it);
        }
    }
    if (request) {
        // The policy travels in the scene: a camera drag's frames skip the server's cache as
        // they skip the local one (RenderPolicy::use_cache means render.cache off).
        Scene scene = *request->scene;
        if (!request->policy.use_cache) scene.render.cache = false;
        // No label map over a connection (kNoLabelsOverConnection, ui/session/label_sync.h): the
        // server draws none either, so the picture matches what the panes can show.
        scene.labels = LabelSettings{};
        const int server_version = c.send_scene(scene_to_json(scene));
        std::lock_guard lock(mutex_);
        request_of_[server_version] = request->version;
        in_flight_ = true;
        in_flight_version_ = request->version;
        in_flight_server_version_ = server_version;
        sent_at_ = std::chrono::steady_clock::now();
    }
    for (auto& [kind, q] : questions) {
        json fields = q.fields;
        fields["type"] = question_type(kind);
        fields["id"] = q.id;
        server::write_frame(c.fd(), std::move(fields));
    }
}

void RemoteWorker::handle(Connection& c, const json& h, const std::vector<std::uint8_t>& payload) {
    const std::string type = h["type"].get<std::string>();
    if (type == "error" && !h.contains("version") && !h.contains("id")) throw server::ServerError(h.value("message", ""));
    if (h.contains("id") && type != "image") return answer(h, payload);
    if (type == "completed") return completed(h);
    if (type != "image" && type != "done" && type != "error") return;  // cancelled, volume_info
    const int server_version = h.value("version", -1);
    std::uint64_t version = 0;
    bool newest = false;
    {
        std::lock_guard lock(mutex_);
        const auto it = request_of_.find(server_version);
        version = it == request_of_.end() ? 0 : it->second;
        newest = in_flight_ && server_version == in_flight_server_version_;
    }
    if (type == "image") {
        // Every patch is shown, stale or not: the server's next rectangles are relative to the
        // picture it has sent, so the UI's texture must hold all of it.
        const json rect = h["rect"];
        RenderUpdate u;
        u.version = version;
        const auto painting = std::chrono::steady_clock::now();
        u.image = std::make_shared<const Image>(c.image());
        c.receive_timing(server_version).painting_ms += ms_since(painting);
        painted_ = u.image;
        u.dirty = Rect{rect[0].get<int>(), rect[1].get<int>(), rect[2].get<int>(), rect[3].get<int>()};
        u.stride = h.value("stride", 1);
        return post(std::move(u));
    }
    if (!newest) return;  // an older version that finished before the server saw the newer one
    const server::ReceiveTiming received = c.take_receive_timing(server_version);
    RenderUpdate u;
    u.version = version;
    u.finished = true;
    if (type == "error") {
        u.error = h.value("message", "");
    } else {
        u.stats = server::stats_from_json(h.value("stats", json::object()));
        // The finished update holds the picture as the local worker's does (its pixels were
        // all posted with their rectangles, so it repaints nothing): the UI may have taken the
        // last rectangle before the done arrived.
        u.image = painted_;
    }
    {
        std::lock_guard lock(mutex_);
        in_flight_ = false;
        round_trip_ms_ = ms_since(sent_at_);
        if (u.error.empty()) {
            server_ms_ = u.stats.ms;
            stages_ = link_stages(h.value("stats", json::object()), received);
        }
        post_to_mailbox(mailbox_, std::move(u));
    }
}

// The server completed the cache of one of this connection's versions while the UI looked: the
// HUD says "(complete)" for it as it does locally (ui/session/worker.h).
void RemoteWorker::completed(const json& h) {
    const int server_version = h.value("version", -1);
    std::lock_guard lock(mutex_);
    const auto it = request_of_.find(server_version);
    if (it == request_of_.end()) return;  // the server's own scene, or a version of another connection
    CompletionReport r;
    r.version = it->second;
    try {
        r.samples = h.value("samples", std::uint64_t(0));
        r.ms = h.value("ms", 0.0);
        r.cache_bytes = h.value("cache_bytes", std::size_t(0));
    } catch (const json::exception&) {
        return;  // a report that does not read says nothing; the pictures are unaffected
    }
    last_completion_ = r;
}

void RemoteWorker::answer(const json& h, const std::vector<std::uint8_t>& payload) {
    const std::uint64_t id = h.value("id", std::uint64_t(0));
    RemoteAnswer a;
    a.id = id;
    {
        std::lock_guard lock(mutex_);
        const auto it = kind_of_.find(id);
        if (it == kind_of_.end()) return;  // not ours (a volume_info asked by nobody)
        a.kind = it->second;
        kind_of_.erase(it);
        const auto sent = asked_.find(a.kind);
        if (sent != asked_.end() && sent->second.id == id) asked_.erase(sent);
    }
    const std::string type = h["type"].get<std::string>();
    try {
        if (type == "error") {
            a.error = h.value("message", "");
        } else if (a.kind == RemoteAnswer::slice) {
            a.slice_image = server::decode_slice(h, payload);
        } else if (a.kind == RemoteAnswer::probe || a.kind == RemoteAnswer::surface_probe) {
            a.probe_sample = server::parse_probe_answer(h);
        } else if (a.kind == RemoteAnswer::pick || a.kind == RemoteAnswer::surface_pick) {
            a.pick_point = server::parse_pick_answer(h);
        } else if (a.kind == RemoteAnswer::files) {
            a.folder = server::parse_folder_answer(h);
        } else if (a.kind == RemoteAnswer::scene_file) {
            a.scene_path = h.value("path", std::string());
            a.scene_json = h.value("scene", json::object());
        } else if (a.kind == RemoteAnswer::focus) {
            a.focus_maps = server::parse_focus_answer(h, welcome().value("scene", json::object()));
        } else {
            a.facts_answer = server::parse_description(h.value("volume", json::object()));
        }
    } catch (const std::exception& e) {
        a.error = std::string("the server's ") + type + " answer does not read: " + e.what();
    }
    std::lock_guard lock(mutex_);
    answers_.push_back(std::move(a));
    wake();  // the next question of this kind may go now
}

}  // namespace vs::ui
