// The explorer's worker when a vseeds-server renders: one network thread per connection sends
// the newest scene (the server cancels the render it replaces), paints the progressive levels'
// rectangles into its picture and posts them through the same mailbox as the local worker; the
// UI thread never waits on the network. It also carries the questions only the server can
// answer (slices, probes, picks, the volume's facts), and keeps the newest request so that a
// reconnect re-sends it and the picture comes back.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <initializer_list>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "ui/remote/file_messages.h"
#include "ui/remote/image_patch.h"
#include "ui/remote/query_messages.h"
#include "ui/session/worker.h"

namespace vs::ui {

// Where the server is: "HOST:PORT" (IPv4 or localhost) and the token it was started with.
struct RemoteTarget {
    std::string host;
    int port = 0;
    std::string token;
    std::string text() const { return host + ":" + std::to_string(port); }
};
// Reads "HOST:PORT"; nullopt, and `problem` saying what is wrong, for anything else.
std::optional<RemoteTarget> parse_remote_target(const std::string& text, std::string& problem);

// A question's answer, tagged with the id its ask_* returned.
struct RemoteAnswer {
    // surface_pick and surface_probe are the render view's hover probe: a pick and a probe on
    // the wire, kept apart from the slicer's probe and the planting pick so neither replaces
    // the other.
    // files and scene_file are the file browser's: a folder of the server's, a scene file read there.
    enum Kind { slice, probe, pick, facts, focus, surface_pick, surface_probe, files, scene_file };
    Kind kind = slice;
    std::uint64_t id = 0;
    std::string error;  // the server refused the question (or the connection went first)
    SliceImage slice_image;
    ProbeSample probe_sample;
    std::optional<glm::dvec3> pick_point;
    server::VolumeDescription facts_answer;
    FocusMaps focus_maps;
    server::ServerFolder folder;
    std::string scene_path;     // scene_file: the file read (canonical, on the server)
    nlohmann::json scene_json;  // scene_file: the scene, complete
};

class RemoteWorker : public Worker {
public:
    // Starts connecting at once (link() tells how it went). srgb8 pixels by default: the
    // explorer shows 8-bit colour, and a quarter of the bytes of f32 crosses a cluster's link
    // faster; f32 is exact (for tests that compare with local renders bit for bit).
    explicit RemoteWorker(RemoteTarget target, server::PixelFormat pixels = server::PixelFormat::srgb8);
    ~RemoteWorker() override;  // says bye and joins the network thread
    RemoteWorker(const RemoteWorker&) = delete;
    RemoteWorker& operator=(const RemoteWorker&) = delete;

    // The request's scene travels whole (a `scene` frame; request.volume is not used).
    void submit(RenderRequest request) override;
    std::optional<RenderUpdate> take() override;
    // Also idle while the connection is down: nothing will come until a reconnect.
    bool idle() const override;
    bool busy() const override;
    // The server's last idle-time completion of its cache that ran to its end (its `completed`
    // frame), under the request version whose scene it completed; nullopt until one came.
    std::optional<CompletionReport> last_completion() const override;
    WorkerLink link() const override;
    // After a drop or refusal: connects again and re-sends the newest request.
    void reconnect() override;

    // The welcome of the current connection (volume summary, the server's scene); null until
    // the first hello succeeds. Kept after a drop.
    nlohmann::json welcome() const;
    // True when the server that welcomed this connection answers `feature` (file_messages.h).
    bool offers(const std::string& feature) const;
    // True while a connection attempt is under way.
    bool connecting() const;
    // Drops the connections made (for tests: the first is 1, a reconnect makes 2).
    int connections() const;

    // Questions, queued until connected; a newer question of a kind replaces a queued one of
    // that kind that has not been sent (newest wins, as for renders), and one of each kind is
    // in flight at a time. Each returns the id its answer will carry.
    std::uint64_t ask(RemoteAnswer::Kind kind, nlohmann::json fields);
    std::uint64_t ask_slice(const server::SliceRequest& request);
    std::uint64_t ask_probe(glm::dvec3 world);
    std::uint64_t ask_pick(const server::PickRequest& request);
    std::uint64_t ask_facts();
    std::uint64_t ask_focus_maps(const server::FocusRequest& request);
    std::uint64_t ask_files(const server::FilesRequest& request);
    std::uint64_t ask_scene_file(const std::string& path);
    std::vector<RemoteAnswer> take_answers();
    // Only the answers of `kinds` (the others stay for whoever asked them: the voxels' and the
    // file browser's questions are taken by different owners).
    std::vector<RemoteAnswer> take_answers_of(std::initializer_list<RemoteAnswer::Kind> kinds);

private:
    struct Question {
        std::uint64_t id = 0;
        nlohmann::json fields;
    };
    class Connection;

    void run();
    void wake();
    void serve(Connection& c);
    void send_waiting(Connection& c);
    void handle(Connection& c, const nlohmann::json& header, const std::vector<std::uint8_t>& payload);
    void answer(const nlohmann::json& header, const std::vector<std::uint8_t>& payload);
    void completed(const nlohmann::json& header);
    void dropped(const std::string& problem);
    void post(RenderUpdate update);

    const RemoteTarget target_;
    const server::PixelFormat pixels_;
    int wake_fd_ = -1;  // an eventfd the network thread polls beside the socket
    mutable std::mutex mutex_;
    std::condition_variable wanted_;
    bool quit_ = false;
    bool want_connection_ = true;
    bool connecting_ = true;
    bool connected_ = false;
    int connections_ = 0;
    std::string problem_;
    nlohmann::json welcome_;
    std::optional<RenderRequest> queued_;
    std::optional<RenderRequest> newest_;  // the last submitted: re-sent after a reconnect
    bool in_flight_ = false;               // the newest sent has not come back done or refused
    std::uint64_t in_flight_version_ = 0;  // its request version
    int in_flight_server_version_ = 0;     // the number the server gave it
    std::map<int, std::uint64_t> request_of_;  // server version -> request version, this connection
    std::chrono::steady_clock::time_point sent_at_;
    std::optional<CompletionReport> last_completion_;
    double round_trip_ms_ = 0.0, server_ms_ = 0.0;
    LinkStages stages_;
    std::optional<RenderUpdate> mailbox_;
    std::shared_ptr<const Image> painted_;  // the picture as last painted (the network thread's)
    std::uint64_t next_question_id_ = 0;
    std::map<RemoteAnswer::Kind, Question> waiting_questions_;   // not sent yet
    std::map<RemoteAnswer::Kind, Question> asked_;               // sent, not answered
    std::map<std::uint64_t, RemoteAnswer::Kind> kind_of_;        // id -> kind, for the answers
    std::vector<RemoteAnswer> answers_;
    std::thread thread_;  // last: starts after everything it uses exists
};

}  // namespace vs::ui
