// vseeds-render: renders a scene headless to PNG, EXR or TIFF through the same core as the explorer.
#include "core/util/allocator_policy.h"
#include "render_cli.h"

int main(int argc, char** argv) {
    vs::keep_image_blocks_in_heap();
    return vs::run_render_cli(argc, argv);
}
