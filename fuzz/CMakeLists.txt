# SPDX-License-Identifier: MIT
# libFuzzer targets (configure with LANDLOC_FUZZ=ON, preset `fuzz`; run with scripts/fuzz.sh).
# The libraries they link carry -fsanitize=fuzzer-no-link (top-level CMakeLists.txt); the
# targets add the libFuzzer main.
set(LANDLOC_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "shared/data with the real DW1000 recordings")
set(LANDLOC_FUZZ_CORPUS ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

function(landloc_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()
landloc_fuzzer(frame_decoder_fuzz landloc_core)
landloc_fuzzer(frame_auth_fuzz landloc_core)
landloc_fuzzer(scenario_parser_fuzz landloc_sim)
landloc_fuzzer(usd_log_reader_fuzz landloc_io)

# Writes / checks the generated seeds (gen_*) with the project's encoders.
add_executable(make_seed_corpus make_seed_corpus.cpp)
target_link_libraries(make_seed_corpus PRIVATE landloc_core landloc_io)

# Corpus regressions: every seed runs once through its fuzzer (-runs=0 replays the corpus and
# stops), and the generated seeds must still be what the encoders write.
set(fuzz_artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts/)
file(MAKE_DIRECTORY ${fuzz_artifacts})
add_test(NAME fuzz_seed_corpus_is_current COMMAND make_seed_corpus check ${LANDLOC_FUZZ_CORPUS})
add_test(NAME fuzz_replay_frame_decoder
         COMMAND frame_decoder_fuzz -runs=0 -artifact_prefix=${fuzz_artifacts} ${LANDLOC_FUZZ_CORPUS}/frame_decoder)
add_test(NAME fuzz_replay_frame_auth
         COMMAND frame_auth_fuzz -runs=0 -artifact_prefix=${fuzz_artifacts} ${LANDLOC_FUZZ_CORPUS}/frame_auth)
add_test(NAME fuzz_replay_scenario_parser
         COMMAND scenario_parser_fuzz -runs=0 -artifact_prefix=${fuzz_artifacts} ${LANDLOC_FUZZ_CORPUS}/scenario_parser
                 ${PROJECT_SOURCE_DIR}/scenarios ${PROJECT_SOURCE_DIR}/scenarios/faults)
set(usd_corpora ${LANDLOC_FUZZ_CORPUS}/usd_log_reader)
set(log00 ${LANDLOC_SHARED_DATA}/util/twr-static-0607-log00/log00)
if(EXISTS ${log00})
  # Seeds cut from a real log, made at test time (the data is not redistributable, data/README §1).
  set(real_seeds ${CMAKE_CURRENT_BINARY_DIR}/real_seeds)
  add_test(NAME fuzz_real_log_seeds COMMAND make_seed_corpus real ${log00} ${real_seeds} log00)
  set_tests_properties(fuzz_real_log_seeds PROPERTIES FIXTURES_SETUP fuzz_real_seeds LABELS fuzz)
  list(APPEND usd_corpora ${real_seeds})
endif()
add_test(NAME fuzz_replay_usd_log_reader
         COMMAND usd_log_reader_fuzz -runs=0 -artifact_prefix=${fuzz_artifacts} ${usd_corpora})
if(EXISTS ${log00})
  set_tests_properties(fuzz_replay_usd_log_reader PROPERTIES FIXTURES_REQUIRED fuzz_real_seeds)
endif()
set_tests_properties(fuzz_seed_corpus_is_current fuzz_replay_frame_decoder fuzz_replay_frame_auth fuzz_replay_scenario_parser
                     fuzz_replay_usd_log_reader PROPERTIES LABELS fuzz TIMEOUT 120)
