// The explorer's Open dialog over a connection: its model (BrowserModel over RemoteFolders)
// lists the server's folders a frame or more after asking, stops Up at the served root, keeps
// the folder shown when the server refuses a path; the server's scene files are read there;
// and the server's idle completion reaches the worker's last_completion, as locally.
#include <filesystem>

#include <gtest/gtest.h>

#include "core/scene_file/scene_json.h"
#include "remote_test_helpers.h"
#include "served_tree.h"
#include "ui/remote/remote_folders.h"
#include "ui/session/browser_model.h"

namespace vs::remote_test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::vector<std::string> names(const ui::BrowserModel& m) {
    std::vector<std::string> out;
    for (const ui::BrowserEntry& e : m.entries()) out.push_back(e.name);
    return out;
}

class RemoteFilesTest : public ::testing::Test {
protected:
    void SetUp() override {
        server_ = tree_.start_server();
        ASSERT_TRUE(server_->started()) << server_->log();
        worker_ = std::make_shared<ui::RemoteWorker>(ui::RemoteTarget{"127.0.0.1", server_->port(), ""});
        folders_ = std::make_shared<ui::RemoteFolders>(worker_);
    }
    // Polls the model as the dialog does once a frame, until the listing asked for came.
    bool listed(ui::BrowserModel& model) {
        return wait_until([&] {
            model.poll();
            return !model.listing();
        });
    }
    server_test::ServedTree tree_;
    std::unique_ptr<ServerProcess> server_;
    std::shared_ptr<ui::RemoteWorker> worker_;
    std::shared_ptr<ui::RemoteFolders> folders_;
};

TEST_F(RemoteFilesTest, TheBrowserListsTheServersFoldersAndUpStopsAtItsRoot) {
    ui::BrowserModel model;
    model.use(folders_);
    EXPECT_FALSE(model.source().local());
    model.enter("");
    // Asked as the worker still connects: the answer cannot be here yet, and the dialog says listing...
    EXPECT_TRUE(model.listing());
    ASSERT_TRUE(listed(model));
    const std::string root = fs::canonical(tree_.root).string();
    EXPECT_EQ(model.folder(), root);
    EXPECT_EQ(names(model), (std::vector<std::string>{"link_in", "link_out", "sub", "other.vseeds.json",
                                                      "same.vseeds.json", "scan.nrrd"}));
    EXPECT_FALSE(model.can_go_up()) << "the server shows nothing above its root";
    EXPECT_EQ(folders_->places({}), std::vector<std::string>{root});

    model.select(2);
    model.enter(model.chosen_path());
    ASSERT_TRUE(listed(model));
    EXPECT_EQ(model.folder(), root + "/sub");
    EXPECT_EQ(names(model), std::vector<std::string>{"deeper.nhdr"});
    EXPECT_EQ(model.selected(), -1);
    ASSERT_TRUE(model.can_go_up());
    model.up();
    ASSERT_TRUE(listed(model));
    EXPECT_EQ(model.folder(), root);

    model.set_all_files(true);
    ASSERT_TRUE(listed(model));
    const std::vector<std::string> all = names(model);
    EXPECT_NE(std::find(all.begin(), all.end(), "notes.txt"), all.end());
}

TEST_F(RemoteFilesTest, APathOutsideTheRootIsRefusedAndTheFolderShownStays) {
    ui::BrowserModel model(folders_);
    model.enter("");
    ASSERT_TRUE(listed(model));
    const std::vector<std::string> before = names(model);
    model.enter("link_out");
    ASSERT_TRUE(listed(model));
    EXPECT_NE(model.error().find("is outside the folder this server shows"), std::string::npos) << model.error();
    EXPECT_EQ(model.folder(), fs::canonical(tree_.root).string());
    EXPECT_EQ(names(model), before);
    model.enter("sub");
    ASSERT_TRUE(listed(model));
    EXPECT_TRUE(model.error().empty());
}

TEST_F(RemoteFilesTest, AServerSceneOfItsVolumeIsReadThereAndAnotherIsRefused) {
    folders_->ask_scene((tree_.root / "same.vseeds.json").string());
    EXPECT_TRUE(folders_->scene_pending());
    std::optional<ui::ServerScene> read;
    ASSERT_TRUE(wait_until([&] { return (read = folders_->take_scene()).has_value(); }));
    EXPECT_TRUE(read->error.empty()) << read->error;
    EXPECT_EQ(scene_from_json(read->scene).matte.seeds.size(), scene_from_json(test_scene()).matte.seeds.size());
    folders_->ask_scene("other.vseeds.json");
    ASSERT_TRUE(wait_until([&] { return (read = folders_->take_scene()).has_value(); }));
    EXPECT_NE(read->error.find("shows another volume"), std::string::npos) << read->error;
    EXPECT_FALSE(folders_->scene_pending());
}

TEST_F(RemoteFilesTest, SwitchingBackToLocalFoldersListsThisMachinesAtOnce) {
    ui::BrowserModel model(folders_);
    model.enter("");
    ASSERT_TRUE(listed(model));
    model.use(std::make_shared<ui::LocalFolders>());
    EXPECT_TRUE(model.entries().empty()) << "the server's entries are not this machine's";
    model.enter((tree_.root / "sub").string());
    EXPECT_FALSE(model.listing());
    EXPECT_EQ(names(model), std::vector<std::string>{"deeper.nhdr"});
    EXPECT_EQ(model.entries()[0].bytes, 1u);
}

TEST_F(RemoteFilesTest, TheServersIdleCompletionBecomesTheWorkersLastCompletion) {
    EXPECT_FALSE(worker_->last_completion());
    const json shell = server_test::opaque_shell(true);
    WorkerRun first = run_requests(*worker_, {request_from(shell, 7)});
    ASSERT_EQ(first.finished.size(), 1u);
    EXPECT_GT(first.finished[0].stats.samples, 0u);
    ASSERT_TRUE(wait_until([&] { return worker_->last_completion().has_value(); }));
    const ui::CompletionReport done = *worker_->last_completion();
    EXPECT_EQ(done.version, 7u) << "the request's version, not the server's";
    EXPECT_GT(done.samples, 0u);
    EXPECT_GT(done.cache_bytes, 0u);
    WorkerRun reveal = run_requests(*worker_, {request_from(server_test::revealed(shell), 8)});
    ASSERT_EQ(reveal.finished.size(), 1u);
    EXPECT_EQ(reveal.finished[0].stats.path, RenderPath::recomposite);
    EXPECT_EQ(reveal.finished[0].stats.samples, 0u);
}

}  // namespace
}  // namespace vs::remote_test
