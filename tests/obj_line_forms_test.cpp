// A differential test of the OBJ loader's two readers (obj_loader.cpp): its
// own line check and tinyobjloader must read every line the same way. Files
// are generated from the forms a line can take (separators, leading and
// trailing blanks, comments, weights and vertex colours, CRLF / LF / lone CR endings, a byte-order
// mark, number spellings, face corner forms, negative indices, polygons), each with a known
// meaning. A file must load as exactly what it means, or, when one line was made invalid, be
// refused with that file and line: never a NaN read as 0 or a face dropped in silence.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "tracer/base/error.h"
#include "tracer/scene/obj_loader.h"

namespace tracer {
namespace {

struct Generated {
  std::string bytes;
  std::vector<glm::vec3> corners;  // the triangles the file means, corner by corner
  size_t bad_line = 0;             // the line made invalid; 0 when the file is valid
};

class LineForms {
 public:
  explicit LineForms(unsigned seed) : random_(seed) {}

  Generated file(bool with_bad_line) {
    Generated out;
    ending_ = pick({"\n", "\r\n", "\r"});
    if (chance(0.2)) out.bytes += "\xEF\xBB\xBF";
    std::vector<glm::vec3> vertices;
    const int faces = 1 + int(random_() % 6);
    const size_t bad_face = with_bad_line ? random_() % size_t(faces) : size_t(-1);
    bool normals = false;
    for (int f = 0; f < faces; ++f) {
      filler(out);
      const int corners = chance(0.3) ? 4 : 3;
      const size_t first = vertices.size();
      for (int c = 0; c < corners; ++c) {
        // Values a decimal spells exactly, so any correct reader gets the same float.
        const glm::vec3 p(float(int(random_() % 64) - 32) / 8.0f, float(c == 1) + float(f),
                          float(c == 2) + 0.25f * float(f));
        vertices.push_back(p);
        std::vector<std::string> words{number(p.x), number(p.y), number(p.z)};
        if (chance(0.1)) words.push_back("1");                          // a weight w
        if (chance(0.1)) words.insert(words.end(), {"0.5", "1", "0"});  // a vertex colour
        line(out, "v", words);
        filler(out);
      }
      if (chance(0.3)) {
        normals = true;
        line(out, "vn", {"0", "0", "1"});
      }
      if (size_t(f) == bad_face) {
        out.bad_line = lines_ + 1;
        bad(out, vertices.size());
        continue;
      }
      std::vector<std::string> words;
      for (int c = 0; c < corners; ++c)
        words.push_back(corner(first + size_t(c), vertices.size(), normals));
      line(out, "f", words);
      // A quad is split into two triangles of its corners; only triangles
      // are checked corner for corner.
      if (corners == 3)
        for (int c = 0; c < 3; ++c) out.corners.push_back(vertices[first + size_t(c)]);
      else
        out.corners.insert(out.corners.end(), 6, glm::vec3(NAN));
    }
    filler(out);
    return out;
  }

 private:
  bool chance(double p) { return std::uniform_real_distribution<double>(0, 1)(random_) < p; }
  std::string pick(std::initializer_list<const char*> options) {
    return *(options.begin() + random_() % options.size());
  }
  std::string blank() { return pick({" ", "\t", "  ", " \t "}); }

  void line(Generated& out, const std::string& key, const std::vector<std::string>& words) {
    std::string text = chance(0.2) ? pick({" ", "\t"}) : "";
    text += key;
    for (const std::string& word : words) text += blank() + word;
    if (chance(0.2)) text += blank();
    if (chance(0.15)) text += blank() + "# " + pick({"note", "v 9 9 9", "f 1 2 3"});
    out.bytes += text + ending_;
    ++lines_;
  }

  // Lines that mean nothing for the geometry.
  void filler(Generated& out) {
    while (chance(0.3)) {
      out.bytes += pick({"", " ", "\t", "#", "# comment", "#v 1 2 3", "  # f 1 2 3", "g group",
                         "o object", "s 1", "s off", "vt 0.5 0.5"}) +
                   ending_;
      ++lines_;
    }
  }

  std::string number(float value) {
    static constexpr const char* kFormats[] = {"%g", "%.6f", "%e", "%+.3E", "%.17g"};
    char text[32];
    std::snprintf(text, sizeof text, kFormats[random_() % std::size(kFormats)], double(value));
    return text;
  }

  // Positive or negative (relative) index, alone or with a normal.
  std::string corner(size_t vertex, size_t defined, bool normals) {
    std::string text =
        chance(0.3) ? std::to_string(long(vertex) - long(defined)) : std::to_string(vertex + 1);
    if (normals && chance(0.5)) text += "//1";
    return text;
  }

  // One line that must be refused, in any of the forms above.
  void bad(Generated& out, size_t defined) {
    const std::pair<const char*, std::vector<std::string>> kBad[] = {
        {"v", {"nan", "0", "0"}},
        {"v", {"0", "-inf", "0"}},
        {"v", {"1", "2"}},
        {"v", {"1", "x", "2"}},
        {"v", {"1e13", "0", "0"}},
        {"f", {"1", "2"}},
        {"f", {"1", "2", std::to_string(defined + 1000)}},  // never defined
        {"f", {"1", "0", "2"}},
        {"f", {"1", "2", "-" + std::to_string(defined + 1)}},
    };
    const auto& [key, words] = kBad[random_() % std::size(kBad)];
    line(out, key, words);
  }

  std::mt19937 random_;
  std::string ending_;
  size_t lines_ = 0;
};

TEST(ObjLineForms, EveryFormLoadsAsItMeansOrNamesItsLine) {
  constexpr int kFiles = 3000;
  int refused = 0;
  for (int i = 0; i < kFiles; ++i) {
    LineForms forms{unsigned(i)};
    const bool with_bad_line = i % 3 == 2;
    const Generated file = forms.file(with_bad_line);
    const std::string path = "forms/" + std::to_string(i) + ".obj";
    SCOPED_TRACE(path + ":\n" + file.bytes);
    try {
      const Scene scene = parse_obj(file.bytes, path, [](const std::string&) {});
      ASSERT_EQ(file.bad_line, 0u) << "loaded though line " << file.bad_line << " is invalid";
      ASSERT_EQ(scene.triangle_count() * 3, file.corners.size());
      for (uint32_t t = 0; t < scene.triangle_count(); ++t)
        for (int c = 0; c < 3; ++c) {
          const glm::vec3 want = file.corners[size_t(t) * 3 + size_t(c)];
          if (std::isnan(want.x)) continue;  // a quad's half
          ASSERT_EQ(scene.vertex(t, c), want) << "triangle " << t << " corner " << c;
        }
    } catch (const InputError& e) {
      ++refused;
      const std::string want = path + ":" + std::to_string(file.bad_line) + ": ";
      ASSERT_NE(file.bad_line, 0u) << "a valid file refused: " << e.what();
      ASSERT_EQ(std::string(e.what()).rfind(want, 0), 0u)
          << e.what() << " should start with " << want;
    }
  }
  EXPECT_EQ(refused, kFiles / 3);
}

// Number spellings beyond printf's: each must load as the value it spells
// (what strtof reads from all of it) or be refused at its line; never read
// as something else by tinyobjloader.
TEST(ObjLineForms, NumberSpellingsReadAsTheyMeanOrAreRefused) {
  for (const char* spelling : {"0x1p3",
                               "0X1P-1",
                               "5.",
                               ".5",
                               "+.5e+1",
                               "-.0",
                               "1e-50",
                               "1e-40",
                               "1.17549435e-38",
                               "00000000000000000000000000000000001",
                               "1e+0000000000000000000000000000000001",
                               "0.50000000000000000000000000000000000000000000000000000001",
                               "123456789012",
                               "0.1",
                               "3.4028235e38",
                               "1d3",
                               "1,5",
                               "1_000",
                               "0x",
                               "e5",
                               "1e",
                               "--1",
                               "+-1",
                               "1e5e5",
                               "0b101",
                               "1.5f",
                               "infinity",
                               "NaN(1)"}) {
    SCOPED_TRACE(spelling);
    const std::string text = std::string("v 0 0 0\nv ") + spelling + " 0 1\nv 0 1 0\nf 1 2 3\n";
    char* end = nullptr;
    const float spelled = std::strtof(spelling, &end);
    try {
      const Scene scene = parse_obj(text, "n.obj", [](const std::string&) {});
      ASSERT_EQ(*end, '\0') << "loaded what strtof does not read whole";
      EXPECT_EQ(scene.vertex(0, 1).x, spelled) << "read as " << scene.vertex(0, 1).x;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("n.obj:2: ", 0), 0u) << e.what();
    }
  }
}

}  // namespace
}  // namespace tracer
