// SVG writer: well-formed, plotter layers at root level, page size, numbers,
// escaping, determinism; the paths parse back to the drawing's points.
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <regex>
#include <sstream>

#include "hatch/core/error.h"
#include "hatch/output/write.h"
#include "support/mesh_suite.h"
#include "sample_drawing.h"

namespace hatch {
namespace {

using test::readFile;
using test::sampleDrawing;

// A very small XML reader: enough for the writer's output (no CDATA, no DTD).
struct Element {
  std::string name;
  std::map<std::string, std::string> attrs;
  std::string text;  // unescaped text directly inside
  int depth = 0;     // 0: the root element
  int parent = -1;
};

std::string unescape(const std::string& s) {
  static const std::pair<const char*, const char*> entities[] = {
      {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&apos;", "'"}, {"&amp;", "&"}};
  std::string out;
  for (size_t i = 0; i < s.size();) {
    bool matched = false;
    for (const auto& [from, to] : entities) {
      if (s.compare(i, std::strlen(from), from) == 0) {
        out += to;
        i += std::strlen(from);
        matched = true;
        break;
      }
    }
    if (!matched) out += s[i++];
  }
  return out;
}

std::vector<Element> parseXml(const std::string& xml) {
  std::vector<Element> elements;
  std::vector<int> open;
  static const std::regex attr(R"re(([A-Za-z_:][-A-Za-z0-9_:.]*)="([^"]*)")re");
  size_t i = 0;
  while ((i = xml.find('<', i)) != std::string::npos) {
    const size_t close = xml.find('>', i);
    if (close == std::string::npos) throw std::runtime_error("unterminated tag");
    const std::string tag = xml.substr(i + 1, close - i - 1);
    const size_t textEnd = xml.find('<', close);
    if (tag[0] == '?' || tag[0] == '!') {
    } else if (tag[0] == '/') {
      if (open.empty() || elements[static_cast<size_t>(open.back())].name != tag.substr(1))
        throw std::runtime_error("mismatched </" + tag.substr(1) + ">");
      open.pop_back();
    } else {
      Element e;
      e.name = tag.substr(0, tag.find_first_of(" \n/"));
      for (std::sregex_iterator it(tag.begin(), tag.end(), attr), end; it != end; ++it)
        e.attrs[(*it)[1]] = unescape((*it)[2]);
      e.depth = static_cast<int>(open.size());
      e.parent = open.empty() ? -1 : open.back();
      elements.push_back(e);
      const bool selfClosing = tag.back() == '/';
      if (!selfClosing) {
        open.push_back(static_cast<int>(elements.size()) - 1);
        if (textEnd != std::string::npos) elements.back().text = unescape(xml.substr(close + 1, textEnd - close - 1));
      }
    }
    i = close + 1;
  }
  if (!open.empty()) throw std::runtime_error("unclosed element");
  return elements;
}

// "M x y L x y x y" -> points
std::vector<Vec2> parsePathData(const std::string& d) {
  std::string s = d;
  for (char& c : s)
    if (c == 'M' || c == 'L') c = ' ';
  std::istringstream in(s);
  in.imbue(std::locale::classic());
  std::vector<Vec2> pts;
  double x, y;
  while (in >> x >> y) pts.emplace_back(x, y);
  return pts;
}

int xmllint(const std::string& file) { return std::system(("xmllint --noout '" + file + "' 2>/dev/null").c_str()); }

TEST(Svg, WellFormedAccordingToXmllint) {
  const std::string dir = test::tempDir("svg-wellformed");
  const std::string file = dir + "/drawing.svg";
  writeDrawing(sampleDrawing(), file, OutputParams{});
  EXPECT_EQ(xmllint(file), 0);
  // The check can fail: a truncated document is rejected
  const std::string text = readFile(file);
  const std::string broken = dir + "/broken.svg";
  writeFileAtomic(broken, text.substr(0, text.size() / 2));
  EXPECT_NE(xmllint(broken), 0);
}

TEST(Svg, EveryLayerIsARootLevelInkscapeLayerWithItsPen) {
  const Drawing d = sampleDrawing();
  const std::vector<Element> xml = parseXml(svgString(d, OutputParams{}));
  ASSERT_FALSE(xml.empty());
  EXPECT_EQ(xml[0].name, "svg");
  EXPECT_EQ(xml[0].attrs.at("xmlns"), "http://www.w3.org/2000/svg");
  EXPECT_EQ(xml[0].attrs.at("xmlns:inkscape"), "http://www.inkscape.org/namespaces/inkscape");
  std::vector<size_t> groups;
  for (size_t i = 0; i < xml.size(); ++i)
    if (xml[i].name == "g") groups.push_back(i);
  ASSERT_EQ(groups.size(), d.layers.size()) << "the empty layer must be declared too";
  std::map<std::string, int> ids;
  for (size_t k = 0; k < groups.size(); ++k) {
    const Element& g = xml[groups[k]];
    const Layer& layer = d.layers[k];
    EXPECT_EQ(g.depth, 1) << "layer groups must be children of <svg> (AxiDraw ignores nested groups)";
    EXPECT_EQ(g.attrs.at("inkscape:groupmode"), "layer");
    EXPECT_EQ(g.attrs.at("inkscape:label"), std::to_string(layer.pen) + " " + layer.name);
    EXPECT_EQ(g.attrs.at("fill"), "none");
    EXPECT_EQ(g.attrs.at("stroke-linecap"), "round");
    EXPECT_EQ(g.attrs.at("stroke-linejoin"), "round");
    EXPECT_DOUBLE_EQ(std::stod(g.attrs.at("stroke-width")), layer.width);
    ++ids[g.attrs.at("id")];
    // Each stroke is one <path> of straight segments directly in its layer
    std::vector<std::vector<Vec2>> paths;
    for (const Element& e : xml)
      if (e.name == "path" && e.parent == static_cast<int>(groups[k])) {
        EXPECT_EQ(e.attrs.at("fill"), "none");
        EXPECT_EQ(e.attrs.at("d").find_first_of("CcQqSsTtAaZz"), std::string::npos) << "polylines only";
        paths.push_back(parsePathData(e.attrs.at("d")));
      }
    ASSERT_EQ(paths.size(), layer.strokes.size()) << layerLabel(layer);
    for (size_t s = 0; s < paths.size(); ++s) {
      ASSERT_EQ(paths[s].size(), layer.strokes[s].points.size());
      for (size_t p = 0; p < paths[s].size(); ++p)
        EXPECT_LE((paths[s][p] - layer.strokes[s].points[p]).lpNorm<Eigen::Infinity>(), 0.5e-3 + 1e-12);
    }
  }
  for (const auto& [id, count] : ids) EXPECT_EQ(count, 1) << "duplicate id " << id;
  for (const Element& e : xml) EXPECT_TRUE(e.name != "g" || e.depth == 1) << "nested group";
}

TEST(Svg, PageSizeCarriesTheUnitAndViewBoxMatches) {
  for (const auto& [unit, w, h, ws, hs] :
       {std::tuple{"mm", 210.0, 297.0, "210mm", "297mm"}, std::tuple{"px", 800.0, 600.5, "800px", "600.5px"},
        std::tuple{"in", 8.5, 11.0, "8.5in", "11in"}}) {
    Drawing d = sampleDrawing();
    d.unit = unit;
    d.width = w;
    d.height = h;
    const std::vector<Element> xml = parseXml(svgString(d, OutputParams{}));
    EXPECT_EQ(xml[0].attrs.at("width"), ws);
    EXPECT_EQ(xml[0].attrs.at("height"), hs);
    std::istringstream vb(xml[0].attrs.at("viewBox"));
    double x0, y0, vw, vh;
    vb >> x0 >> y0 >> vw >> vh;
    EXPECT_EQ(x0, 0.0);
    EXPECT_EQ(y0, 0.0);
    EXPECT_EQ(vw, w);
    EXPECT_EQ(vh, h);
  }
  Drawing bad = sampleDrawing();
  bad.unit = "cubits";
  EXPECT_THROW(svgString(bad, OutputParams{}), Error);
  bad = sampleDrawing();
  bad.width = 0;
  try {
    svgString(bad, OutputParams{});
    FAIL() << "zero width accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::Usage);
  }
}

TEST(Svg, TitleAndDescriptionAreEscapedAndRoundTrip) {
  Drawing d = sampleDrawing();
  const std::vector<Element> xml = parseXml(svgString(d, OutputParams{}));
  std::string title, desc;
  for (const Element& e : xml) {
    if (e.name == "title") title = e.text;
    if (e.name == "desc") desc = e.text;
  }
  EXPECT_EQ(title, d.title);
  EXPECT_EQ(desc, d.description);
  const std::string raw = svgString(d, OutputParams{});
  EXPECT_EQ(raw.find("<test>"), std::string::npos);
  EXPECT_NE(raw.find("bunny &lt;test&gt; &amp; &quot;quotes&quot; &apos;apos&apos;"), std::string::npos);
  // Characters XML forbids and invalid UTF-8 do not break the document
  d.title = std::string("ctrl\x01\x1b-bad\xff\xfe-ok\xc3\xa9\ttab");
  const std::string dir = test::tempDir("svg-escape");
  writeDrawing(d, dir + "/t.svg", OutputParams{});
  EXPECT_EQ(xmllint(dir + "/t.svg"), 0);
  EXPECT_EQ(xmlEscape(d.title), "ctrl-bad\xEF\xBF\xBD\xEF\xBF\xBD-ok\xc3\xa9\ttab");
}

TEST(Svg, NumbersHaveFixedPrecisionWithoutNegativeZero) {
  EXPECT_EQ(formatNumber(1.0, 3), "1");
  EXPECT_EQ(formatNumber(1.23456, 3), "1.235");
  EXPECT_EQ(formatNumber(-1.2, 3), "-1.2");
  EXPECT_EQ(formatNumber(100.0, 3), "100");
  EXPECT_EQ(formatNumber(0.1 + 0.2, 3), "0.3");
  EXPECT_EQ(formatNumber(-0.0001, 3), "0");
  EXPECT_EQ(formatNumber(-0.0, 3), "0");
  EXPECT_EQ(formatNumber(1e-7, 6), "0");
  EXPECT_EQ(formatNumber(123456.789, 0), "123457");
  EXPECT_EQ(formatNumber(2.0 / 3.0, 12), "0.666666666667");
  EXPECT_THROW(formatNumber(std::nan(""), 3), Error);
  // Coordinates in the document obey the option
  for (const int precision : {0, 1, 2, 4}) {
    OutputParams o;
    o.precision = precision;
    const std::string svg = svgString(sampleDrawing(), o);
    static const std::regex number(R"(-?\d+(\.(\d+))?)");
    for (const Element& e : parseXml(svg)) {
      if (e.name != "path") continue;
      const std::string d = e.attrs.at("d");
      for (std::sregex_iterator it(d.begin(), d.end(), number), end; it != end; ++it) {
        EXPECT_LE(static_cast<int>((*it)[2].length()), precision) << it->str();
        EXPECT_NE(it->str(), "-0");
        if ((*it)[2].length() > 0) {
          EXPECT_NE(it->str().back(), '0') << "trailing zero in " << it->str();
        }
      }
    }
  }
}

TEST(Svg, ByteIdenticalAcrossRuns) {
  const std::string dir = test::tempDir("svg-repro");
  writeDrawing(sampleDrawing(), dir + "/a.svg", OutputParams{});
  writeDrawing(sampleDrawing(), dir + "/b.svg", OutputParams{});
  const std::string a = readFile(dir + "/a.svg"), b = readFile(dir + "/b.svg");
  ASSERT_GT(a.size(), 1000u);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, svgString(sampleDrawing(), OutputParams{}));
}

TEST(Svg, RasterisedByRsvgMatchesOurRasterizer) {
  // rsvg-convert reads the SVG the way browsers/Inkscape do: same ink in the same
  // places as our own rasteriser proves coordinates, y direction and widths.
  const Drawing d = sampleDrawing();
  const std::string dir = test::tempDir("svg-rsvg");
  writeDrawing(d, dir + "/d.svg", OutputParams{});
  const std::string png = dir + "/d.png";
  ASSERT_EQ(std::system(("rsvg-convert -d 96 -p 96 -b white -o '" + png + "' '" + dir + "/d.svg'").c_str()), 0);
  const GrayImage theirs = test::readPngGray(png);
  // Per-point widths are ignored in SVG: compare against the drawing without them
  Drawing plain = d;
  for (Layer& l : plain.layers)
    for (Stroke& s : l.strokes) s.widths.clear();
  const GrayImage ours = rasterize(plain, 96.0 / 25.4);
  ASSERT_EQ(theirs.cols, ours.cols);
  ASSERT_EQ(theirs.rows, ours.rows);
  const double inkTheirs = test::inkOf(theirs), inkOurs = test::inkOf(ours);
  std::printf("[ svg ] ink (pixels): rsvg %.1f, rasterize %.1f\n", inkTheirs, inkOurs);
  EXPECT_GT(inkOurs, 1000.0);
  EXPECT_NEAR(inkTheirs, inkOurs, 0.03 * inkOurs);
  // Where the ink is: a pixel-wise difference well below the total
  double diff = 0;
  for (size_t i = 0; i < ours.pixels.size(); ++i) diff += std::abs(int(ours.pixels[i]) - int(theirs.pixels[i])) / 255.0;
  EXPECT_LT(diff, 0.1 * inkOurs);
}

TEST(Svg, UnknownExtensionIsAUsageError) {
  EXPECT_EQ(outputFormatFor("a/b.SVG"), OutputFormat::Svg);
  EXPECT_EQ(outputFormatFor("x.Pdf"), OutputFormat::Pdf);
  EXPECT_EQ(outputFormatFor("x.png"), OutputFormat::Png);
  const std::string dir = test::tempDir("svg-ext");
  for (const std::string name : {"/x.jpg", "/x", "/x.svg.bak"}) {
    try {
      writeDrawing(sampleDrawing(), dir + name, OutputParams{});
      FAIL() << name << " accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), Error::Kind::Usage) << name;
      EXPECT_NE(std::string(e.what()).find(".svg"), std::string::npos) << "message names the choices: " << e.what();
    }
    EXPECT_FALSE(test::fileExists(dir + name));
  }
}

}  // namespace
}  // namespace hatch
