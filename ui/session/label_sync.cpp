// The label map following the scene: compare what is loaded with what is named, load the difference.
#include "label_sync.h"

namespace vs::ui {
namespace {

bool same_files(const LabelSettings& a, const LabelSettings& b) { return a.path == b.path && a.table == b.table; }

std::string loaded_text(const SceneLabels& labels) {
    std::string text = "Label map " + labels.map.name() + ": " + std::to_string(labels.map.present().size()) +
                       " labels.";
    for (const std::string& note : labels.map.notes()) text += " Note: " + note;
    for (const std::string& note : labels.table.notes()) text += " " + note;
    return text;
}

}  // namespace

void LabelSync::sync(EditedScene& st, Message& message) {
    if (!st.volume) return;
    const LabelSettings& want = st.scene.labels;
    if (job_ && job_->done()) {
        // A load for settings or a scan no longer current is dropped.
        if (same_files(job_->settings(), want) && job_->scan() == st.volume) {
            if (job_->result()) {
                st.labels = job_->result();
                message.say(loaded_text(*st.labels), false);
            } else {
                failed_ = job_->settings();
                failed_scan_ = st.volume->id();
                message.say(job_->error(), true);
            }
        }
        job_.reset();
    }
    if (want.path.empty()) {
        st.labels.reset();
        return;
    }
    if (!st.volume->holds_voxels()) {
        st.labels.reset();
        if (want.path != refused_path_)
            message.say(std::string(kNoLabelsOverConnection) + " (labels.path " + want.path + ").", true);
        refused_path_ = want.path;
        return;
    }
    if (st.labels && st.labels->loaded_for(want) && st.labels->scan == st.volume->id()) return;
    st.labels.reset();  // another map's, or on another grid
    if (same_files(failed_, want) && failed_scan_ == st.volume->id()) return;
    if (job_ && same_files(job_->settings(), want) && job_->scan() == st.volume) return;
    job_ = std::make_unique<LabelLoadJob>(want, st.volume);  // a stale job is cancelled and joined
}

}  // namespace vs::ui
