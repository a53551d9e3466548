# Phase family tests (docs/phases.md).
granvdw_test(phase_classifier_test SOURCES phase_classifier_test.cpp LIBS granvdw_phase)
granvdw_test(phase_steady_state_test SOURCES steady_state_test.cpp LIBS granvdw_phase)
granvdw_test(phase_tools_test SOURCES phase_tools_test.cpp LIBS granvdw_phase)
# Runs the simulator and the analyzer on a short real trajectory.
granvdw_test(phase_run_classifier_test SOURCES run_classifier_test.cpp LIBS granvdw_phase)
add_dependencies(phase_run_classifier_test granvdw-sim granvdw-analyze)
granvdw_test(phase_criteria_test SOURCES phase_criteria_test.cpp LIBS granvdw_phase)
# The labelled corpus (corpus/corpus.csv): its synthetic files are written by
# phase_corpus_synthetic, its simulated ones by corpus/make_simulated.py.
add_executable(phase_corpus_synthetic corpus/make_synthetic.cpp)
target_link_libraries(phase_corpus_synthetic PRIVATE granvdw_phase)
target_include_directories(phase_corpus_synthetic PRIVATE ${PROJECT_SOURCE_DIR}/tests)
granvdw_test(phase_corpus_test SOURCES corpus_test.cpp LIBS granvdw_phase)
