// vseeds-server: keeps a volume and the renderer's caches between edits and renders for one
// client at a time over TCP (protocol: app/server/README.md); under mpirun, every rank renders
// its part and rank 0 serves the client.
#include <atomic>
#include <csignal>
#include <functional>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "app/render_ranks.h"
#include "app/server/in_process_backend.h"
#include "app/server/listen_address.h"
#include "app/server/open_scene.h"
#include "app/server/served_files.h"
#include "app/server/server.h"
#include "core/util/allocator_policy.h"
#include "core/util/escaped_text.h"
#include "core/util/memory_budget.h"
#include "core/util/thread_priority.h"
#ifdef VSEEDS_WITH_MPI
#include "app/mpi/mpi_session.h"
#include "app/server/mpi_backend.h"
#endif

namespace {

std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler sets it");

void on_signal(int) { g_stop.store(true); }

// Every rank installs it: mpirun passes a SIGTERM or SIGINT on to all ranks, and the ranks
// other than 0 must not die of it but wait for rank 0 to tell them to stop.
void stop_on_signals() {
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    std::signal(SIGPIPE, SIG_IGN);  // a client gone mid-send is an error return, not a death
}

struct Options {
    std::string path, listen = "127.0.0.1:7070", token;
    std::string files;  // the folder the clients' file browser shows (empty: the opened file's)
    int nice = vs::render_nice;
};

// What serves once the scene is open: on rank 0 (or the one process) the backend it serves
// with; every other rank renders what rank 0 hands out until it stops, and gets none.
using MakeBackend = std::function<std::unique_ptr<vs::server::RenderBackend>(vs::server::Opened&)>;

int run(const Options& o, vs::RenderRanks& ranks, const MakeBackend& make_backend) {
    const bool speaks = ranks.writes_outputs();
    try {
        vs::server::ListenAddress address;
        ranks.together(false, [&] {
            // Before the scene's load starts the readers' and the renderer's threads.
            vs::set_process_nice(o.nice);
            address = vs::server::parse_listen_address(o.listen);
            if (!vs::server::is_loopback(address) && o.token.empty())
                throw std::invalid_argument("listening on " + address.host +
                                            " lets other machines connect: give --token SECRET (clients send it in "
                                            "their hello), or listen on 127.0.0.1 and reach it through an ssh tunnel");
        });
        vs::server::Opened opened = vs::server::open_scene(o.path, ranks);
        // Rank 0 alone serves the client, so its file system is the one shown.
        std::optional<vs::server::ServedFiles> files;
        ranks.together(false, [&] {
            if (speaks) files.emplace(o.files.empty() ? vs::server::default_files_root(o.path) : o.files);
        });
        if (speaks) std::cerr << opened.notes;
        int port = 0, listen_fd = -1;
        ranks.together(false, [&] {
            if (speaks) listen_fd = vs::server::open_listener(address, port);
        });
        stop_on_signals();
        const std::unique_ptr<vs::server::RenderBackend> backend = make_backend(opened);
        if (!backend) return 0;
        std::cout << "listening on " << address.host << ":" << port << std::endl;  // flushed: tests read it
        std::mutex log_mutex;
        const vs::server::Log log = [&log_mutex](const std::string& line) {
            std::lock_guard lock(log_mutex);
            std::cerr << "vseeds-server: " << vs::one_line(line) << std::endl;
        };
        const vs::server::SessionRules rules{o.token, {}, 10000, files ? &*files : nullptr};
        vs::server::serve(listen_fd, *backend, opened.scene, rules, log, g_stop);
        ::close(listen_fd);
        return 0;
    } catch (const vs::RankFailure& e) {
        if (speaks)
            std::cerr << "vseeds-server: " << (e.name_rank() ? "rank " + std::to_string(e.rank()) + ": " : "error: ")
                      << vs::one_line(e.what()) << "\n";
        return 1;
    } catch (const std::exception& e) {
        if (ranks.count() == 1) {
            std::cerr << "vseeds-server: error: " << vs::one_line(vs::error_message(e)) << "\n";
            return 1;
        }
        // Outside every agreed step: the other ranks would wait for this one for ever.
        std::cerr << "vseeds-server: rank " << ranks.rank() << ": " << vs::one_line(vs::error_message(e)) << "\n";
        ranks.abort_run();
        return 1;
    }
}

// Every rank parses the same arguments alike; rank 0 alone speaks. The exit code when the
// program ends here.
std::optional<int> parse_arguments(CLI::App& app, int argc, char** argv, bool speaks) {
    try {
        app.parse(argc, argv);
        return std::nullopt;
    } catch (const CLI::CallForHelp& e) {
        return speaks ? app.exit(e) : 0;
    } catch (const CLI::ParseError& e) {
        if (speaks) std::cerr << "vseeds-server: error: " << vs::one_line(e.what()) << " (see --help)\n";
        return 2;
    }
}

}  // namespace

int main(int argc, char** argv) {
    vs::keep_image_blocks_in_heap();
    CLI::App app{"vseeds-server: keep a volume loaded and render it for one client at a time over TCP"};
    Options o;
    app.add_option("file", o.path, "a volume or a scene file (.json)")->required();
    app.add_option("--listen", o.listen, "ADDR:PORT to listen on (default 127.0.0.1:7070; port 0 picks a free one)");
    app.add_option("--token", o.token, "a secret every client must send in its hello (required off loopback)");
    app.add_option("--files", o.files,
                   "DIR whose files (and folders below) the clients' file browser shows (default: the folder of FILE)");
    app.add_option("--nice", o.nice,
                   "the nice value the server renders at, 0 (normal) to 19; the default, 10, is the explorer's own "
                   "render threads': an explorer on the same machine keeps its display rate")
        ->check(CLI::Range(0, 19));
#ifdef VSEEDS_WITH_MPI
    // MPI starts only when mpirun started this process: a plain run is the one-process server.
    if (vs::launched_by_mpirun()) {
        std::unique_ptr<vs::MpiSession> session;
        try {
            session = std::make_unique<vs::MpiSession>(argc, argv, /*threads=*/true);
        } catch (const std::exception& e) {
            std::cerr << "vseeds-server: error: " << vs::one_line(e.what()) << "\n";
            return 1;
        }
        vs::MpiRanks ranks;
        if (const std::optional<int> code = parse_arguments(app, argc, argv, ranks.writes_outputs())) return *code;
        const vs::server::ServerComms comms(ranks.comm());
        return run(o, ranks, [&](vs::server::Opened& opened) -> std::unique_ptr<vs::server::RenderBackend> {
            vs::server::VolumeSummary summary = vs::server::summarise_ranks(ranks, *opened.volume);
            if (ranks.rank() != 0) {
                vs::server::serve_rank_renders(ranks, comms, opened.volume, opened.scene.base_dir, opened.labels);
                return nullptr;
            }
            return std::make_unique<vs::server::MpiBackend>(ranks, comms, opened.volume, std::move(summary),
                                                             opened.scene.base_dir, opened.labels);
        });
    }
#endif
    if (const std::optional<int> code = parse_arguments(app, argc, argv, true)) return *code;
    vs::RenderRanks one_process;
    return run(o, one_process, [](vs::server::Opened& opened) -> std::unique_ptr<vs::server::RenderBackend> {
        return std::make_unique<vs::server::InProcessBackend>(opened.volume, opened.labels);
    });
}
