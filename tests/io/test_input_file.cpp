// read_input_file: only regular files, a size limit, valid UTF-8, errno reasons; and the
// loaders' plain messages for empty and non-UTF-8 files (issue 20 "Inputs").
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "vibwalk/io/input_file.hpp"
#include "vibwalk/model/loader.hpp"

namespace vibwalk::io {
namespace {

std::string temp_dir(const std::string& name) {
  const std::string dir =
      ::testing::TempDir() + "/vibwalk_io_" + name + "_" + std::to_string(::getpid());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string problem(const std::string& path, std::size_t limit = kMaxInputBytes) {
  InputError e;
  const auto text = read_input_file(path, "model file", &e, limit);
  EXPECT_FALSE(text.has_value());
  return std::to_string(e.line) + ": " + e.message;
}

TEST(InputFile, ReadsARegularFileWhole) {
  const std::string dir = temp_dir("ok");
  const std::string text = "<a>caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x99\x82</a>\n";
  InputError e;
  const auto got = read_input_file(write(dir + "/m.xml", text), "model file", &e);
  ASSERT_TRUE(got.has_value()) << e.message;
  EXPECT_EQ(*got, text);
  // Exactly at the limit is fine.
  EXPECT_TRUE(read_input_file(dir + "/m.xml", "model file", &e, text.size()).has_value());
}

TEST(InputFile, RefusesWhatIsNotARegularFileBeforeReading) {
  const std::string dir = temp_dir("kinds");
  EXPECT_EQ(problem(dir), "0: the model file is a folder, not a regular file");
  EXPECT_EQ(problem("/dev/zero"), "0: the model file is a device, not a regular file");
  const std::string fifo = dir + "/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Opened without waiting for a writer, refused without reading.
  EXPECT_EQ(problem(fifo), "0: the model file is a FIFO, not a regular file");
  EXPECT_EQ(problem(dir + "/none.xml"), "0: cannot open the model file: No such file or directory");
}

TEST(InputFile, RefusesAFileOverTheLimit) {
  const std::string dir = temp_dir("big");
  const std::string path = write(dir + "/m.xml", std::string(100, 'x'));
  EXPECT_EQ(problem(path, 99), "0: the model file is larger than the 99 bytes limit (100 bytes)");
  EXPECT_EQ(kMaxInputBytes, 64u * 1024 * 1024);
  const std::string mib = write(dir + "/big.xml", std::string((1 << 20) + 1, 'x'));
  EXPECT_EQ(problem(mib, std::size_t{1} << 20),
            "0: the model file is larger than the 1 MiB limit (1048577 bytes)");
}

TEST(InputFile, RefusesInvalidUtf8WithItsLine) {
  const std::string dir = temp_dir("utf8");
  // Latin-1 e-acute on line 3.
  const std::string path = write(dir + "/m.xml", "<a>\n<b/>\n<c name=\"caf\xe9\"/>\n</a>\n");
  EXPECT_EQ(problem(path), "3: the model file is not valid UTF-8 (byte 0xe9)");
}

TEST(InputFile, Utf8Rules) {
  int line = 0;
  std::size_t byte = 0;
  EXPECT_TRUE(valid_utf8(""));
  EXPECT_TRUE(valid_utf8("\xf4\x8f\xbf\xbf"));  // U+10FFFF
  EXPECT_TRUE(valid_utf8("\xed\x9f\xbf"));      // U+D7FF
  for (const char* bad : {"\xc0\x80", "\xe0\x80\x80", "\xed\xa0\x80", "\xf4\x90\x80\x80",
                          "\xf5\x80\x80\x80", "\x80", "\xe2\x82", "\xc3\x28", "\xff"}) {
    EXPECT_FALSE(valid_utf8(bad, &line, &byte)) << bad;
    EXPECT_EQ(line, 1);
    EXPECT_EQ(byte, 0u);
  }
  EXPECT_FALSE(valid_utf8("ok\n\nx\xe9y", &line, &byte));
  EXPECT_EQ(line, 3);
  EXPECT_EQ(byte, 5u);
  EXPECT_EQ(utf8_problem("name=caf\xe9"), "is not valid UTF-8 (byte 0xe9 at offset 8)");
  EXPECT_EQ(utf8_problem("name=caf\xc3\xa9"), "");
}

TEST(InputFile, ModelLoaderMessagesArePlain) {
  const std::string dir = temp_dir("loader");
  Diagnostics d;
  EXPECT_FALSE(load_model(write(dir + "/empty.xml", ""), d).has_value());
  EXPECT_EQ(d.format(), dir +
                            "/empty.xml:1: error: malformed XML: the file holds no XML element "
                            "(it is empty or only whitespace)\n");
  Diagnostics d2;
  EXPECT_FALSE(load_model_from_string("<vibwalk_model>\n<subject name=\"\xe9\"/>", "m.xml", d2));
  EXPECT_EQ(d2.format(), "m.xml:2: error: the file is not valid UTF-8 (byte 0xe9)\n");
  Diagnostics d3;
  EXPECT_FALSE(load_model(dir, d3).has_value());
  EXPECT_EQ(d3.format(), dir + ": error: the model file is a folder, not a regular file\n");
  Diagnostics d4;
  EXPECT_FALSE(load_model_from_string("<vibwalk_model>\n<subject\n", "m.xml", d4));
  EXPECT_EQ(d4.format().find("Line number"), std::string::npos) << d4.format();
  EXPECT_EQ(d4.format().find("XML_ERROR"), std::string::npos) << d4.format();
}

}  // namespace
}  // namespace vibwalk::io
