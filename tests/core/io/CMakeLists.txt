# SPDX-License-Identifier: MIT
# One test binary per source file under core/io (writers add theirs below).
motioncuts_add_test(text_file_test SOURCES text_file_test.cpp LIBS motioncuts::core_io)
motioncuts_add_test(text_scanner_test SOURCES text_scanner_test.cpp LIBS motioncuts::core_io)
motioncuts_add_test(csv_reader_test SOURCES csv_reader_test.cpp LIBS motioncuts::core_io)
motioncuts_add_test(asf_reader_test SOURCES asf_reader_test.cpp LIBS motioncuts::core_io)
motioncuts_add_test(amc_reader_test SOURCES amc_reader_test.cpp LIBS motioncuts::core_io)
motioncuts_add_test(bvh_reader_test SOURCES bvh_reader_test.cpp LIBS motioncuts::core_io Eigen3::Eigen)
motioncuts_add_test(clip_loader_test SOURCES clip_loader_test.cpp LIBS motioncuts::core_io)
motioncuts_add_test(ground_truth_reader_test SOURCES ground_truth_reader_test.cpp LIBS motioncuts::core_io)
# The broken-file corpus (tests/data/broken/EXPECTED.tsv) exercises all the readers above,
# and the library file's (core/library).
motioncuts_add_test(broken_file_corpus_test SOURCES broken_file_corpus_test.cpp LIBS motioncuts::core_io motioncuts::core_library)
# Writers.
motioncuts_add_test(atomic_file_writer_test SOURCES atomic_file_writer_test.cpp LIBS motioncuts::core_io)
motioncuts_add_test(csv_writer_test SOURCES csv_writer_test.cpp LIBS motioncuts::core_io)
find_package(nlohmann_json 3 REQUIRED)
# The cut writers' tests read back with GroundTruthReader and check the JSON with nlohmann-json.
motioncuts_add_test(cuts_writer_test SOURCES cuts_writer_test.cpp LIBS motioncuts::core_io nlohmann_json::nlohmann_json)
motioncuts_add_test(amc_writer_test SOURCES amc_writer_test.cpp LIBS motioncuts::core_io)
motioncuts_add_test(bvh_writer_test SOURCES bvh_writer_test.cpp LIBS motioncuts::core_io Eigen3::Eigen)
motioncuts_add_test(demo_clip_test SOURCES demo_clip_test.cpp LIBS motioncuts::core_io)
# Every writer above through every injected fault (core/io/file_system.h's seam).
motioncuts_add_test(writer_faults_test SOURCES writer_faults_test.cpp LIBS motioncuts::core_io)
motioncuts_add_test(atomic_file_set_test SOURCES atomic_file_set_test.cpp LIBS motioncuts::core_io)
motioncuts_add_test(scoped_file_system_test SOURCES scoped_file_system_test.cpp LIBS motioncuts::core_io)
