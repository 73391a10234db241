// The mailbox hand-off every worker shares.
#include "worker.h"

namespace vs::ui {

void post_to_mailbox(std::optional<RenderUpdate>& mailbox, RenderUpdate update) {
    if (mailbox && mailbox->image) {
        if (!update.image) {
            // An error report must not drop pixels the UI has not uploaded yet.
            update.image = mailbox->image;
            update.dirty = mailbox->dirty;
        } else if (mailbox->image->width != update.image->width || mailbox->image->height != update.image->height) {
            update.dirty = update.image->bounds();  // a new size replaces the texture whole
        } else {
            update.dirty = update.dirty.united(mailbox->dirty);
        }
    }
    mailbox = std::move(update);
}

}  // namespace vs::ui
