// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/vision/pfm.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

using namespace quadrobot::vision;
namespace fs = std::filesystem;

namespace {

class PfmTest : public ::testing::Test {
protected:
    void SetUp() override {
        m_dir =
            fs::temp_directory_path() /
            ("quadrobot_pfm_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
             "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(m_dir);
    }
    void TearDown() override { fs::remove_all(m_dir); }

    fs::path write(const std::string &name, const std::string &bytes) {
        const fs::path file = m_dir / name;
        std::ofstream(file, std::ios::binary) << bytes;
        return file;
    }

    fs::path m_dir;
};

std::string floatBytes(float value, bool littleEndian) {
    std::uint32_t word = 0;
    std::memcpy(&word, &value, 4);
    std::string out(4, '\0');
    for (int i = 0; i < 4; ++i) {
        const int shift = littleEndian ? 8 * i : 8 * (3 - i);
        out[static_cast<std::size_t>(i)] = static_cast<char>((word >> shift) & 0xFF);
    }
    return out;
}

void expectThrowsNaming(const fs::path &file, const std::string &fragment) {
    try {
        readPfm(file);
        FAIL() << "no exception for " << file;
    } catch (const std::runtime_error &e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(file.string()), std::string::npos) << what;
        EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
}

} // namespace

// Hand-written 2x2 files: rows are stored bottom-to-top, so the first float is (x0, y1).
class PfmByteOrder : public PfmTest, public ::testing::WithParamInterface<bool> {};

TEST_P(PfmByteOrder, DecodesHandWrittenFileBottomRowFirst) {
    const bool little = GetParam();
    std::string body;
    for (float v : {3.0f, 4.0f, 1.5f, -2.25f})
        body += floatBytes(v, little);
    const fs::path file =
        write("a.pfm", std::string("Pf\n2 2\n") + (little ? "-1.0" : "1.0") + "\n" + body);
    const cv::Mat m = readPfm(file);
    ASSERT_EQ(m.type(), CV_32FC1);
    ASSERT_EQ(m.size(), cv::Size(2, 2));
    EXPECT_EQ(m.at<float>(0, 0), 1.5f);
    EXPECT_EQ(m.at<float>(0, 1), -2.25f);
    EXPECT_EQ(m.at<float>(1, 0), 3.0f);
    EXPECT_EQ(m.at<float>(1, 1), 4.0f);
}

TEST_P(PfmByteOrder, RoundTripsExactlyIncludingInfinity) {
    cv::Mat image(3, 5, CV_32FC1);
    for (int i = 0; i < 15; ++i)
        image.at<float>(i / 5, i % 5) = 0.125f * static_cast<float>(i) - 1.0f;
    image.at<float>(2, 4) = std::numeric_limits<float>::infinity();
    const fs::path file = m_dir / "rt.pfm";
    writePfm(file, image, GetParam());
    const cv::Mat back = readPfm(file);
    ASSERT_EQ(back.size(), image.size());
    EXPECT_EQ(cv::countNonZero(back != image), 0);
}

INSTANTIATE_TEST_SUITE_P(BothEndians, PfmByteOrder, ::testing::Values(true, false),
                         [](const auto &paramInfo) { return paramInfo.param ? "Little" : "Big"; });

TEST_F(PfmTest, ReadsColourMaps) {
    cv::Mat image(2, 3, CV_32FC3, cv::Scalar(1.0f, 2.0f, 3.0f));
    const fs::path file = m_dir / "c.pfm";
    writePfm(file, image);
    const cv::Mat back = readPfm(file);
    ASSERT_EQ(back.type(), CV_32FC3);
    EXPECT_EQ(back.at<cv::Vec3f>(1, 2), cv::Vec3f(1.0f, 2.0f, 3.0f));
}

TEST_F(PfmTest, RejectsMissingFile) {
    expectThrowsNaming(m_dir / "none.pfm", "cannot open");
}

TEST_F(PfmTest, RejectsWrongMagic) {
    expectThrowsNaming(write("m.pfm", "P6\n2 2\n255\n"), "not a PFM");
}

TEST_F(PfmTest, RejectsMalformedHeader) {
    expectThrowsNaming(write("h.pfm", "Pf\n2 x\n-1\n"), "malformed");
}

TEST_F(PfmTest, RejectsZeroScale) {
    expectThrowsNaming(write("z.pfm", "Pf\n1 1\n0\n" + floatBytes(1.0f, true)), "scale");
}

TEST_F(PfmTest, RejectsImplausibleSize) {
    expectThrowsNaming(write("s.pfm", "Pf\n0 5\n-1\n"), "size");
}

TEST_F(PfmTest, RejectsTruncatedBody) {
    expectThrowsNaming(write("t.pfm", "Pf\n2 2\n-1\n" + floatBytes(1.0f, true)), "truncated");
}

// A header promising 4.6 GB over a 1-byte body is refused with both sizes, before anything is
// allocated (the pfm fuzzer's out-of-memory input, tests/fuzz/regressions/pfm/).
TEST_F(PfmTest, RejectsAHeaderLargerThanTheFileBeforeAllocating) {
    expectThrowsNaming(write("h.pfm", "PF\n18212\n 21162\n1\n@"),
                       "expected 4624828128 bytes of float data, the file has 1");
}
