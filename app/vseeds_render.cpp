// vseeds-render: renders a scene headless to PNG, EXR or TIFF through the same core as the explorer.
#include "render_cli.h"

int main(int argc, char** argv) { return vs::run_render_cli(argc, argv); }
