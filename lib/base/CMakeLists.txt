# Foundation shared by every stage: errors, atomic output files, hashes, provenance, JSON documents.
valvemap_add_library(NAME base
  SOURCES atomic_file.cc sha256.cc provenance.cc json_document.cc number_text.cc tools_directory.cc summary.cc
          parallel_chunks.cc
  DEPS nlohmann_json::nlohmann_json OpenSSL::Crypto)
target_compile_definitions(valvemap_base PRIVATE VALVEMAP_VERSION="${PROJECT_VERSION}")

valvemap_add_test(NAME base_test
  SOURCES test/atomic_file_test.cc test/sha256_test.cc test/json_document_test.cc
          test/number_text_test.cc test/summary_test.cc test/parallel_chunks_test.cc
  DEPS valvemap::base)
