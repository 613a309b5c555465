#include <gtest/gtest.h>

#include "bad_inputs.hpp"
#include "mesh_test_data.hpp"
#include "meshspline/error.hpp"
#include "meshspline/mesh_soup.hpp"

namespace meshspline {
namespace {

std::string read_error(const std::filesystem::path& path) {
  try {
    read_polygon_soup(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(read without error)";
}

TEST(BadInputs, EachUnreadableFileNamesTheProblemAndWhere) {
  for (const test::BadInput& input : test::unreadable_inputs()) {
    const std::string message = read_error(test::bad(input.file));
    for (const std::string& part : input.message_parts) {
      EXPECT_NE(message.find(part), std::string::npos)
          << input.file << ": '" << message << "' lacks '" << part << "'";
    }
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(BadInputs, TenMillionDigitNumber) {
  const std::string message = read_error(test::scratch_file("huge.obj", test::huge_number_obj()));
  EXPECT_NE(message.find("huge.obj:1: vertex coordinate 1 '1777"), std::string::npos) << message;
  EXPECT_NE(message.find("(10000001 characters)' is out of the range of a double"),
            std::string::npos)
      << message;
}

TEST(BadInputs, MissingFile) {
  EXPECT_NE(read_error(test::bad("does_not_exist.obj")).find("does_not_exist.obj: no such file"),
            std::string::npos);
}

}  // namespace
}  // namespace meshspline
