// toolchain/common/host_io: numbers (whole text, finite, in range), options, JSON, bounded reads.
#include "toolchain/common/host_io.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>

using namespace cocarry::hostio;

namespace {

std::string why_number(const std::string& text, const Range& r = Range::any()) {
  double v = 42;
  std::string why;
  EXPECT_FALSE(parse_number(text, r, v, why)) << text;
  EXPECT_EQ(v, 42) << "out must be left unchanged on failure";
  return why;
}

std::string tmp_dir() {
  char tmpl[] = "/tmp/cocarry_hostio_XXXXXX";
  const char* d = ::mkdtemp(tmpl);
  return d ? d : "/tmp";
}

}  // namespace

TEST(HostIoNumber, AcceptsWholeFiniteNumbers) {
  double v = 0;
  std::string why;
  EXPECT_TRUE(parse_number("2.5", Range::any(), v, why));
  EXPECT_EQ(v, 2.5);
  EXPECT_TRUE(parse_number("-1e-3", Range::any(), v, why));
  EXPECT_EQ(v, -1e-3);
  EXPECT_TRUE(parse_number("3600", Range::positive(3600), v, why));
  EXPECT_EQ(v, 3600);
}

TEST(HostIoNumber, RejectsTextTrailingAndEmpty) {
  EXPECT_NE(why_number("abc").find("'abc' is not a number"), std::string::npos);
  EXPECT_NE(why_number("1.5s").find("not a number"), std::string::npos);
  EXPECT_NE(why_number(" 1").find("not a number"), std::string::npos);
  EXPECT_NE(why_number("").find("empty"), std::string::npos);
  EXPECT_NE(why_number(std::string("1\0002", 3)).find("not a number"), std::string::npos);
}

TEST(HostIoNumber, RejectsNonFiniteAndOverflow) {
  EXPECT_NE(why_number("nan").find("not a finite number"), std::string::npos);
  EXPECT_NE(why_number("inf").find("not a finite number"), std::string::npos);
  EXPECT_NE(why_number("-infinity").find("not a finite number"), std::string::npos);
  EXPECT_NE(why_number("1e999").find("out of range of a double"), std::string::npos);
  EXPECT_NE(why_number("-1e999").find("out of range of a double"), std::string::npos);
}

TEST(HostIoNumber, RangeEnds) {
  EXPECT_EQ(why_number("0", Range::positive(3600)), "0 is not in (0, 3600]");
  EXPECT_EQ(why_number("3600.5", Range::positive(3600)), "3600.5 is not in (0, 3600]");
  EXPECT_EQ(why_number("-1", Range::non_negative()), "-1 is not >= 0");
  EXPECT_EQ(why_number("1e300", Range::magnitude(10)), "1e+300 is not in [-10, 10]");
  double v = 0;
  std::string why;
  EXPECT_TRUE(parse_number("0", Range::non_negative(), v, why));
  EXPECT_FALSE(check_number(NAN, Range::any(), why));
  EXPECT_EQ(why, "nan is not a finite number");
}

TEST(HostIoNumber, Integers) {
  long long v = 7;
  std::string why;
  EXPECT_TRUE(parse_integer("12", 0, 100, v, why));
  EXPECT_EQ(v, 12);
  EXPECT_TRUE(parse_integer("1e3", 0, 10000, v, why));
  EXPECT_EQ(v, 1000);
  EXPECT_FALSE(parse_integer("1.5", 0, 100, v, why));
  EXPECT_NE(why.find("not an integer"), std::string::npos);
  EXPECT_FALSE(parse_integer("101", 0, 100, v, why));
  EXPECT_EQ(why, "101 is not in [0, 100]");
  EXPECT_FALSE(parse_integer("99999999999999999999", 0, 100, v, why));
  EXPECT_NE(why.find("out of range"), std::string::npos);
  EXPECT_FALSE(parse_integer("1e300", 0, 100, v, why));
  EXPECT_FALSE(parse_integer("nan", 0, 100, v, why));
  EXPECT_EQ(v, 1000);
}

TEST(HostIoNumber, Lists) {
  std::vector<double> v;
  std::string why;
  EXPECT_TRUE(parse_number_list("1,2,3", ',', 3, Range::any(), v, why));
  EXPECT_EQ(v, (std::vector<double>{1, 2, 3}));
  EXPECT_FALSE(parse_number_list("1,2", ',', 3, Range::any(), v, why));
  EXPECT_FALSE(parse_number_list("1,2,3,", ',', 3, Range::any(), v, why));
  EXPECT_FALSE(parse_number_list("1,nan,3", ',', 3, Range::any(), v, why));
  EXPECT_NE(why.find("item 2"), std::string::npos);
}

TEST(HostIoOptions, NamesTheOption) {
  const char* args[] = {"tool", "--duration", "abc", "--out"};
  Options o(4, const_cast<char**>(args), 1);
  std::string a;
  ASSERT_TRUE(o.next(a));
  double d = 0;
  EXPECT_FALSE(o.number(a, Range::positive(), d));
  EXPECT_EQ(o.error(), "--duration: 'abc' is not a number");
  Options o2(4, const_cast<char**>(args), 3);
  ASSERT_TRUE(o2.next(a));
  std::string v;
  EXPECT_FALSE(o2.value(a, v));
  EXPECT_EQ(o2.error(), "--out needs a value");
  EXPECT_FALSE(o2.next(a));
  Options o3(4, const_cast<char**>(args), 1);
  EXPECT_FALSE(o3.unknown("--dur"));
  EXPECT_EQ(o3.error(), "unknown option '--dur'");
}

TEST(HostIoJson, NumbersAndStrings) {
  EXPECT_EQ(json_number(NAN), "null");
  EXPECT_EQ(json_number(INFINITY), "null");
  EXPECT_EQ(json_number(-INFINITY), "null");
  EXPECT_EQ(json_number(0.5, "%.3f"), "0.500");
  EXPECT_EQ(json_string("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(json_string("x\ny\x01"), "\"x\\ny\\u0001\"");
}

TEST(HostIoFiles, ReadsBoundedRegularFiles) {
  const std::string dir = tmp_dir();
  const std::string f = dir + "/a.txt";
  std::ofstream(f) << "hello";
  std::string text, error;
  EXPECT_TRUE(read_text_file(f, text, error));
  EXPECT_EQ(text, "hello");
  EXPECT_FALSE(read_text_file(f, text, error, 4));
  EXPECT_NE(error.find("larger than 4 bytes"), std::string::npos);
  EXPECT_FALSE(read_text_file(dir, text, error));
  EXPECT_NE(error.find("is a directory"), std::string::npos);
  EXPECT_FALSE(read_text_file("/dev/urandom", text, error));
  EXPECT_NE(error.find("not a regular file"), std::string::npos);
  EXPECT_FALSE(read_text_file(dir + "/missing", text, error));
  EXPECT_NE(error.find("cannot open"), std::string::npos);
  std::remove(f.c_str());
}

TEST(HostIoFiles, OutputFolders) {
  const std::string dir = tmp_dir();
  std::string error;
  EXPECT_TRUE(prepare_output_dir(dir + "/x/y", error)) << error;
  struct stat st {};
  EXPECT_EQ(::stat((dir + "/x/y").c_str(), &st), 0);
  const std::string f = dir + "/file";
  std::ofstream(f) << "x";
  EXPECT_FALSE(prepare_output_dir(f, error));
  EXPECT_NE(error.find("not a directory"), std::string::npos);
  EXPECT_FALSE(prepare_output_dir(f + "/sub", error));
  EXPECT_TRUE(check_output_file(dir + "/out.json", error));
  EXPECT_FALSE(check_output_file(dir, error));
  EXPECT_FALSE(check_output_file(dir + "/nofolder/out.json", error));
  if (::geteuid() != 0) {  // root writes anywhere
    const std::string ro = dir + "/ro";
    ::mkdir(ro.c_str(), 0555);
    EXPECT_FALSE(prepare_output_dir(ro, error));
    EXPECT_NE(error.find("not writable"), std::string::npos);
  }
}
