// Quality measures of an illustration (see scene.h).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "hatch/illustrate/tone.h"
#include "hatch/output/write.h"
#include "hatch/view/shading.h"
#include "scene.h"

namespace hatch::test {
namespace {

using Image = std::vector<double>;

// Separable Gaussian blur, sigma in pixels, zero outside.
Image blur(const Image& in, int cols, int rows, double sigma) {
  const int r = std::max(1, static_cast<int>(std::ceil(3 * sigma)));
  std::vector<double> k(2 * r + 1);
  for (int i = -r; i <= r; ++i) k[i + r] = std::exp(-0.5 * i * i / (sigma * sigma));
  const double s = std::accumulate(k.begin(), k.end(), 0.0);
  for (double& v : k) v /= s;
  Image tmp(in.size(), 0.0), out(in.size(), 0.0);
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x) {
      double acc = 0;
      for (int i = std::max(-r, -x); i <= std::min(r, cols - 1 - x); ++i)
        acc += k[i + r] * in[static_cast<size_t>(y) * cols + x + i];
      tmp[static_cast<size_t>(y) * cols + x] = acc;
    }
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x) {
      double acc = 0;
      for (int i = std::max(-r, -y); i <= std::min(r, rows - 1 - y); ++i)
        acc += k[i + r] * tmp[static_cast<size_t>(y + i) * cols + x];
      out[static_cast<size_t>(y) * cols + x] = acc;
    }
  return out;
}

std::vector<double> ranks(const std::vector<double>& v) {
  std::vector<size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j < order.size() && v[order[j]] == v[order[i]]) ++j;
    for (size_t k = i; k < j; ++k) r[order[k]] = 0.5 * (i + j - 1);
    i = j;
  }
  return r;
}

double pearson(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = static_cast<double>(a.size());
  const double ma = std::accumulate(a.begin(), a.end(), 0.0) / n, mb = std::accumulate(b.begin(), b.end(), 0.0) / n;
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

// Ink-weighted mean coherence of the structure tensor (gradient scale ~ a pen width,
// integration scale ~ two line spacings).
double coherence(const InkImage& img, const std::vector<char>& mask, double sigmaIntegration) {
  const int W = img.cols, H = img.rows;
  const Image s = blur(img.ink, W, H, std::max(0.7, 0.35 * kUnitsPerMm * img.ppu));
  Image jxx(s.size(), 0.0), jxy(s.size(), 0.0), jyy(s.size(), 0.0);
  for (int y = 1; y + 1 < H; ++y)
    for (int x = 1; x + 1 < W; ++x) {
      const size_t i = static_cast<size_t>(y) * W + x;
      const double gx = 0.5 * (s[i + 1] - s[i - 1]), gy = 0.5 * (s[i + W] - s[i - W]);
      jxx[i] = gx * gx;
      jxy[i] = gx * gy;
      jyy[i] = gy * gy;
    }
  jxx = blur(jxx, W, H, sigmaIntegration);
  jxy = blur(jxy, W, H, sigmaIntegration);
  jyy = blur(jyy, W, H, sigmaIntegration);
  double num = 0, den = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    const double tr = jxx[i] + jyy[i];
    if (!mask[i] || tr <= 1e-12) continue;
    const double c = std::sqrt((jxx[i] - jyy[i]) * (jxx[i] - jyy[i]) + 4 * jxy[i] * jxy[i]) / tr;
    num += tr * c;
    den += tr;
  }
  return den > 0 ? num / den : 0.0;
}

}  // namespace

InkImage inkImage(const Illustration& ill, const Camera& camera, double ppu) {
  // The drawing the writers would see (outline layer aside), rasterized like the PNG.
  Drawing drawing;
  drawing.width = camera.width;
  drawing.height = camera.height;
  drawing.layers = {ill.hatch, ill.cross, ill.silhouette};
  const GrayImage gray = rasterize(drawing, ppu);
  InkImage img;
  img.ppu = ppu;
  img.cols = gray.cols;
  img.rows = gray.rows;
  img.ink.resize(gray.pixels.size());
  for (size_t i = 0; i < gray.pixels.size(); ++i) img.ink[i] = 1.0 - gray.pixels[i] / 255.0;
  return img;
}

Quality measure(const Scene& scene, const Illustration& ill, const IllustrationParams& params, bool withCoherence) {
  const double ppu = 1.5;
  const InkImage img = inkImage(ill, scene.camera, ppu);
  const ToneImage tone = computeLambertTone(scene.soup, scene.camera, *scene.depth, Vec3::Zero());
  const int W = img.cols, H = img.rows;
  const size_t N = static_cast<size_t>(W) * H;
  // Model mask and darkness at every ink pixel.
  std::vector<char> mask(N, 0);
  Image dark(N, 0.0), maskD(N, 0.0);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const double d = tone.atDrawing((x + 0.5) / ppu, (y + 0.5) / ppu);
      const size_t i = static_cast<size_t>(y) * W + x;
      if (d < 0) continue;
      mask[i] = 1;
      maskD[i] = 1.0;
      dark[i] = d;
    }
  Quality q;
  double length = 0.0;
  for (const Stroke& st : ill.hatch.strokes)
    for (size_t i = 1; i < st.points.size(); ++i) length += (st.points[i] - st.points[i - 1]).norm();
  q.meanStroke = ill.hatch.strokes.empty() ? 0.0 : length / ill.hatch.strokes.size() / params.unitsPerMm;
  // Ink off the silhouette: ink farther than one thick stroke width from the model.
  const int R =
      static_cast<int>(std::ceil(std::max(params.silhouetteWidth, params.penWidth) * params.unitsPerMm * ppu)) + 1;
  double inkTotal = 0, inkOff = 0, inkOn = 0, area = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const size_t i = static_cast<size_t>(y) * W + x;
      const double v = img.ink[i];
      inkTotal += v;
      if (mask[i]) { inkOn += v; area += 1; }
      if (v == 0.0 || mask[i]) continue;
      bool nearModel = false;
      for (int dy = -R; dy <= R && !nearModel; ++dy)
        for (int dx = -R; dx <= R && !nearModel; ++dx) {
          const int xx = x + dx, yy = y + dy;
          if (xx >= 0 && yy >= 0 && xx < W && yy < H && dx * dx + dy * dy <= R * R &&
              mask[static_cast<size_t>(yy) * W + xx])
            nearModel = true;
        }
      if (!nearModel) inkOff += v;
    }
  q.inkOff = inkTotal > 0 ? inkOff / inkTotal : 0.0;
  q.inkArea = area > 0 ? inkOn / area : 0.0;
  // Tone: normalised blur (inside the model only) of ink and darkness, a few strokes wide.
  const double sigma = 2.5 * params.spacing * params.unitsPerMm * ppu;
  Image inkM(N), darkM(N);
  for (size_t i = 0; i < N; ++i) { inkM[i] = mask[i] ? img.ink[i] : 0.0; darkM[i] = dark[i]; }
  const Image bm = blur(maskD, W, H, sigma), bi = blur(inkM, W, H, sigma), bd = blur(darkM, W, H, sigma);
  std::vector<double> a, b;
  const int stride = 3;
  for (int y = 0; y < H; y += stride)
    for (int x = 0; x < W; x += stride) {
      const size_t i = static_cast<size_t>(y) * W + x;
      if (!mask[i] || bm[i] < 0.25) continue;
      a.push_back(bi[i] / bm[i]);
      b.push_back(bd[i] / bm[i]);
    }
  q.spearman = a.size() > 2 ? pearson(ranks(a), ranks(b)) : 0.0;
  if (withCoherence) {
    q.coherence = coherence(img, mask, 2.0 * params.spacing * params.unitsPerMm * ppu);
    Illustration hatchOnly;
    hatchOnly.hatch = ill.hatch;
    q.hatchCoherence =
        coherence(inkImage(hatchOnly, scene.camera, ppu), mask, 2.0 * params.spacing * params.unitsPerMm * ppu);
  }
  // Mean raw ink per tone level of the Lambert cosine (headlight: cosine = 1 - darkness).
  double sum[4] = {0, 0, 0, 0}, cnt[4] = {0, 0, 0, 0};
  for (size_t i = 0; i < N; ++i) {
    if (!mask[i]) continue;
    const double c = 1.0 - dark[i];
    const int l = static_cast<int>(classifyTone(c, c, params));
    sum[l] += img.ink[i];
    cnt[l] += 1;
  }
  for (int l = 0; l < 4; ++l) q.levelInk[l] = cnt[l] > 0 ? sum[l] / cnt[l] : 0.0;
  return q;
}

std::string describe(const Quality& q) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "spearman %.3f  ink_off %.4f  coherence %.3f (hatch %.3f)  stroke %.1f mm  ink_area %.3f  level_ink h "
                "%.3f m %.3f s %.3f sil %.3f",
                q.spearman, q.inkOff, q.coherence, q.hatchCoherence, q.meanStroke, q.inkArea, q.levelInk[0],
                q.levelInk[1], q.levelInk[2], q.levelInk[3]);
  return buf;
}

}  // namespace hatch::test
