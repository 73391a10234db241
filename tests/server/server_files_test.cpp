// The server's file list (list_files) and its scene files (read_scene): what lies below the
// served root is listed as the explorer lists its own folders; `..`, absolute paths and
// symbolic links that lead outside the root are refused with the root named.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/scene_file/scene_json.h"
#include "server_process.h"
#include "served_tree.h"
#include "server_test_helpers.h"
#include "ui/remote/file_messages.h"

namespace vs::server_test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using server::Client;

class ServerFiles : public ::testing::Test {
protected:
    void SetUp() override {
        server_ = tree_.start_server();
        ASSERT_TRUE(server_->started()) << server_->log();
        client_ = std::make_unique<Client>("127.0.0.1", server_->port());
        welcome_ = client_->hello();
    }
    server::ServerFolder list(const std::string& path, bool all_files = false) {
        const server::Frame f = client_->wait_for_answer(client_->ask("list_files", server::files_request_json({path, all_files})));
        EXPECT_EQ(f.header["type"], "list_files");
        return server::parse_folder_answer(f.header);
    }
    // The refusal's message of a list_files that must fail.
    std::string refusal(const std::string& type, const json& fields) {
        try {
            client_->wait_for_answer(client_->ask(type, fields));
        } catch (const server::ServerError& e) {
            return e.what();
        }
        ADD_FAILURE() << type << " " << fields.dump() << " was answered";
        return {};
    }
    ServedTree tree_;
    std::unique_ptr<ServerProcess> server_;
    std::unique_ptr<Client> client_;
    json welcome_;
};

std::vector<std::string> names(const server::ServerFolder& f) {
    std::vector<std::string> out;
    for (const ui::BrowserEntry& e : f.entries) out.push_back(e.name);
    return out;
}

TEST_F(ServerFiles, TheWelcomeOffersTheFileQuestionsAndTheCompletion) {
    EXPECT_TRUE(server::welcome_offers(welcome_, server::kListFilesFeature)) << welcome_.dump();
    EXPECT_TRUE(server::welcome_offers(welcome_, server::kReadSceneFeature));
    EXPECT_TRUE(server::welcome_offers(welcome_, server::kCompletedFeature));
    EXPECT_EQ(welcome_["protocol"], 2);
    EXPECT_FALSE(server::welcome_offers(json::object(), server::kListFilesFeature)) << "an older server lists none";
}

TEST_F(ServerFiles, TheRootIsListedAsTheExplorerListsAFolder) {
    const server::ServerFolder f = list("");
    const std::string root = fs::canonical(tree_.root).string();
    EXPECT_EQ(f.path, root);
    EXPECT_EQ(f.root, root);
    // Folders first, then files, in natural order; notes.txt only with all_files.
    EXPECT_EQ(names(f), (std::vector<std::string>{"link_in", "link_out", "sub", "other.vseeds.json", "same.vseeds.json",
                                                  "scan.nrrd"}));
    for (const ui::BrowserEntry& e : f.entries) {
        if (e.name == "sub" || e.name == "link_in" || e.name == "link_out") {
            EXPECT_EQ(e.kind, ui::EntryKind::folder);
        }
        if (e.name == "scan.nrrd") {
            EXPECT_EQ(e.kind, ui::EntryKind::volume);
            EXPECT_EQ(e.bytes, 10u);
        }
        if (e.name == "same.vseeds.json") {
            EXPECT_EQ(e.kind, ui::EntryKind::scene);
        }
    }
    const std::vector<std::string> all = names(list("", true));
    EXPECT_NE(std::find(all.begin(), all.end(), "notes.txt"), all.end());
}

TEST_F(ServerFiles, FoldersBelowTheRootAreListedByRelativeOrAbsolutePath) {
    const std::string sub = fs::canonical(tree_.root / "sub").string();
    EXPECT_EQ(list("sub").path, sub);
    EXPECT_EQ(names(list("sub")), std::vector<std::string>{"deeper.nhdr"});
    EXPECT_EQ(list(sub).path, sub);
    // A link that stays inside the root is followed, to the folder it names.
    EXPECT_EQ(list("link_in").path, sub);
    // `..` that comes back inside is the folder it comes back to.
    EXPECT_EQ(list("sub/..").path, fs::canonical(tree_.root).string());
}

TEST_F(ServerFiles, PathsLeavingTheRootAreRefusedWithTheRootNamed) {
    const std::string root = fs::canonical(tree_.root).string();
    for (const std::string& path : {std::string(".."), std::string("sub/../.."), std::string("link_out"),
                                    tree_.outside.string(), std::string("/")}) {
        const std::string message = refusal("list_files", server::files_request_json({path, false}));
        EXPECT_NE(message.find("is outside the folder this server shows (" + root), std::string::npos) << path << ": " << message;
    }
    EXPECT_NE(refusal("list_files", server::files_request_json({"missing", false})).find("missing"), std::string::npos);
    EXPECT_NE(refusal("list_files", server::files_request_json({"scan.nrrd", false})).find("is not a folder"),
              std::string::npos);
    EXPECT_NE(refusal("list_files", {{"path", 7}}).find("\"path\" must be a string"), std::string::npos);
    EXPECT_NE(refusal("read_scene", server::read_scene_request_json("link_out/secret.vseeds.json")).find("is outside"),
              std::string::npos);
    // The session goes on.
    EXPECT_EQ(list("").path, root);
}

TEST_F(ServerFiles, AServerSceneOfItsVolumeIsReadAndAnotherVolumesIsRefused) {
    const server::Frame f = client_->wait_for_answer(client_->ask("read_scene", server::read_scene_request_json("same.vseeds.json")));
    EXPECT_EQ(f.header["path"], fs::canonical(tree_.root / "same.vseeds.json").string());
    const Scene read = scene_from_json(f.header["scene"]);
    const Scene written = scene_from_json(test_scene());
    EXPECT_EQ(read.matte.seeds.size(), written.matte.seeds.size());
    EXPECT_EQ(read.image.width, written.image.width);
    // The scene read is one the session accepts as it is.
    const int v = client_->send_scene(f.header["scene"]);
    EXPECT_FALSE(client_->wait_for(v).done.is_null());
    const std::string message = refusal("read_scene", server::read_scene_request_json("other.vseeds.json"));
    EXPECT_NE(message.find("shows another volume"), std::string::npos) << message;
    EXPECT_NE(refusal("read_scene", server::read_scene_request_json("scan.nrrd")).find("scan.nrrd"), std::string::npos);
}

TEST(ServerFilesDefault, WithoutFilesTheOpenedScenesFolderIsListedAndTheWelcomeSaysSo) {
    auto server = start_test_server("files_default.vseeds.json");
    ASSERT_TRUE(server->started()) << server->log();
    auto client = welcomed_client(server->port());
    const server::Frame f = client->wait_for_answer(client->ask("list_files", server::files_request_json({"", false})));
    const std::string folder = fs::canonical(fs::path(::testing::TempDir())).string();
    EXPECT_EQ(server::parse_folder_answer(f.header).root, folder);
}

TEST(ServerFilesDefault, AFilesFolderThatIsNoneStopsTheServerWithItsName) {
    ServerProcess server({write_scene_file(test_scene(), "files_missing.vseeds.json"), "--listen", "127.0.0.1:0",
                          "--files", "/nonexistent/served"});
    EXPECT_FALSE(server.started());
    EXPECT_EQ(server.exit_code(), 1);
    EXPECT_NE(server.log().find("(--files), /nonexistent/served, is not one this server can list"), std::string::npos)
        << server.log();
}

}  // namespace
}  // namespace vs::server_test
