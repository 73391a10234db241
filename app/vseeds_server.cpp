// vseeds-server: keeps a volume and the renderer's caches between edits and renders for one
// client at a time over TCP (protocol: app/server/README.md).
#include <atomic>
#include <csignal>
#include <iostream>
#include <mutex>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "core/util/allocator_policy.h"
#include "core/util/escaped_text.h"
#include "core/util/memory_budget.h"
#include "app/server/in_process_backend.h"
#include "app/server/listen_address.h"
#include "app/server/open_scene.h"
#include "app/server/server.h"

namespace {

std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler sets it");

void on_signal(int) { g_stop.store(true); }

void stop_on_signals() {
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    std::signal(SIGPIPE, SIG_IGN);  // a client gone mid-send is an error return, not a death
}

}  // namespace

int main(int argc, char** argv) {
    vs::keep_image_blocks_in_heap();
    CLI::App app{"vseeds-server: keep a volume loaded and render it for one client at a time over TCP"};
    std::string path, listen = "127.0.0.1:7070", token;
    app.add_option("file", path, "a volume or a scene file (.json)")->required();
    app.add_option("--listen", listen, "ADDR:PORT to listen on (default 127.0.0.1:7070; port 0 picks a free one)");
    app.add_option("--token", token, "a secret every client must send in its hello (required off loopback)");
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::cerr << "vseeds-server: error: " << vs::one_line(e.what()) << " (see --help)\n";
        return 2;
    }
    try {
        const vs::server::ListenAddress address = vs::server::parse_listen_address(listen);
        if (!vs::server::is_loopback(address) && token.empty())
            throw std::invalid_argument("listening on " + address.host +
                                        " lets other machines connect: give --token SECRET (clients send it in "
                                        "their hello), or listen on 127.0.0.1 and reach it through an ssh tunnel");
        vs::server::Opened opened = vs::server::open_scene(path);
        std::cerr << opened.notes;
        vs::server::InProcessBackend backend(opened.volume);
        int port = 0;
        const int listen_fd = vs::server::open_listener(address, port);
        stop_on_signals();
        std::cout << "listening on " << address.host << ":" << port << std::endl;  // flushed: tests read it
        std::mutex log_mutex;
        const vs::server::Log log = [&log_mutex](const std::string& line) {
            std::lock_guard lock(log_mutex);
            std::cerr << "vseeds-server: " << vs::one_line(line) << std::endl;
        };
        vs::server::serve(listen_fd, backend, opened.scene, {token, {}, 10000}, log, g_stop);
        ::close(listen_fd);
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "vseeds-server: error: " << vs::one_line(vs::error_message(e)) << "\n";
        return 1;
    }
}
