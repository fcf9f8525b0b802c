seaway_add_library(engine SOURCES
  src/frank_close_fit.cpp
  src/gdf_mesh.cpp
  src/green_function_2d.cpp
  src/hull.cpp
  src/hydro_database.cpp
  src/hydrostatics.cpp
  src/lewis_section.cpp
  src/mass_model.cpp
  src/memory_kernel_set.cpp
  src/offsets_table.cpp
  src/section_contour.cpp
  src/sectional_loads.cpp
  src/strip_theory.cpp
  src/vessel_file.cpp
  src/wamit_reader.cpp
  src/integrator.cpp
  src/rigid_body.cpp
  src/cummins_model.cpp
  src/cummins_body_file.cpp
  src/station_hydrostatics.cpp
  src/simulator.cpp
  src/modal_sections.cpp
  src/modal_simulator.cpp
)
target_link_libraries(seaway_engine PUBLIC seaway::kernels seaway::spectra Eigen3::Eigen
                                     PRIVATE tomlplusplus::tomlplusplus Boost::headers)
target_sources(seaway_engine PRIVATE
  src/cummins_simulator.cpp
  src/campaign_file.cpp
  src/campaign_runner.cpp
  src/campaign_references.cpp
  src/campaign_results.cpp
  src/campaign_simulators.cpp
  src/modal_sections_cache.cpp
)
target_link_libraries(seaway_engine PUBLIC seaway::db PRIVATE TBB::tbb)
target_link_libraries(seaway_engine PRIVATE TBB::tbb)
target_sources(seaway_engine PRIVATE src/modal_decay.cpp)
target_sources(seaway_engine PRIVATE src/campaign_long_term.cpp)
target_sources(seaway_engine PRIVATE src/ikeda_roll_damping.cpp)
target_sources(seaway_engine PRIVATE src/modal_submergence.cpp)
target_sources(seaway_engine PRIVATE src/modal_fk_instantaneous.cpp)
target_sources(seaway_engine PRIVATE src/modal_submergence_force.cpp)
