// vseeds-render: renders a scene headless to PNG, EXR or TIFF through the same core as the explorer; under mpirun, one rank of a data-parallel render.
#include "core/util/allocator_policy.h"
#include "render_cli.h"
#include "render_ranks.h"
#ifdef VSEEDS_WITH_MPI
#include "mpi/mpi_ranks.h"
#endif

int main(int argc, char** argv) {
    vs::keep_image_blocks_in_heap();
#ifdef VSEEDS_WITH_MPI
    // MPI starts only when mpirun started this process: a plain run is the one-process program.
    if (vs::launched_by_mpirun()) {
        vs::MpiSession session(argc, argv);
        vs::MpiRanks ranks;
        return vs::run_render_cli(argc, argv, ranks);
    }
#endif
    vs::RenderRanks one_process;
    return vs::run_render_cli(argc, argv, one_process);
}
