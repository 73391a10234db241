# vseeds_mpi: one rank of a data-parallel vseeds-render or vseeds-server (loading its box,
# reductions, failure agreement, direct-send compositing, per-rank stats; for the server, work
# handed out by rank 0, renders in step level by level and cancels relayed to every rank). MPI
# stays out of core/: the core renders a part and composites partial images, and knows nothing
# of how ranks talk.
add_library(vseeds_mpi STATIC mpi_session.cpp mpi_ranks.cpp rank_agreement.cpp direct_send.cpp rank_stats.cpp
  rank_work.cpp cancel_relay.cpp lockstep_render.cpp lockstep_completion.cpp behind_opaque.cpp)
target_include_directories(vseeds_mpi PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(vseeds_mpi PUBLIC vseeds_core MPI::MPI_CXX Threads::Threads PRIVATE vseeds_warnings)
