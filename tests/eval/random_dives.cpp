#include "random_dives.h"

#include <cmath>
#include <cstdio>

namespace random_dives {

namespace {

constexpr uint64_t kGolden = 0x9e3779b97f4a7c15ull;

// splitmix64's finaliser.
uint64_t Mix(uint64_t x) {
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

uint64_t Fnv1a(const char *s) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (; *s; ++s)
    h = (h ^ uint8_t(*s)) * 0x100000001b3ull;
  return h;
}

bool IsPool(const Dive &d) {
  return d.Get("backdrop") == "pool";
}

// A switch on with probability p, never in a pool (no fish, plants, corals or marine snow in
// chlorinated water).
void NotInPool(Stream &s, Dive *d, const char *name, double p) {
  d->Set(name, !IsPool(*d) && s.Chance(p));
}

// The ranges. A real dive: the paper's 1-2 Hz flutter kick; a following robot a few metres
// behind; recreational depths; turbidity over the source's whole 0..1 scale (visibility about
// 50 m down to 8 m); the cameras and rates of ROVs and action cameras. Nothing is excluded
// because a tracker fails on it.
const std::vector<Dimension> kDimensions = {
    {"seed", "uniform 1 .. 2^31-1",
     [](Stream &s, Dive *d) { d->Set("seed", std::to_string(1 + s.Next() % 0x7ffffffe)); }},
    {"diver", "false on every 6th dive (indexes 5, 11, ...), else true",
     [](Stream &, Dive *d) { d->Set("diver", (d->index + 1) % kDiverFreeEvery != 0); }},
    {"fin-color", "uniform over yellow, orange, blue, black, white",
     [](Stream &s, Dive *d) {
       static const char *const colors[] = {"yellow", "orange", "blue", "black", "white"};
       d->Set("fin-color", colors[s.Integer(0, 4)]);
     }},
    {"kick-frequency", "uniform 1.0 .. 2.0 Hz (the paper: 1-2 Hz)",
     [](Stream &s, Dive *d) { d->Set("kick-frequency", s.Uniform(1.0, 2.0)); }},
    {"kick-jitter", "uniform 0 .. 0.15",
     [](Stream &s, Dive *d) { d->Set("kick-jitter", s.Uniform(0.0, 0.15)); }},
    {"path", "swimming away 50%, turning 30%, side-on (lateral) 20%",
     [](Stream &s, Dive *d) {
       const int path = s.Pick({0.5, 0.3, 0.2});
       d->Set("turning", path == 1);
       d->Set("lateral", path == 2);
     }},
    {"glide", "25%: kicking pauses for seconds",
     [](Stream &s, Dive *d) { d->Set("glide", s.Chance(0.25)); }},
    {"exit", "20%: the diver leaves the view and comes back",
     [](Stream &s, Dive *d) { d->Set("exit", s.Chance(0.2)); }},
    {"distance", "uniform 2 .. 8 m",
     [](Stream &s, Dive *d) { d->Set("distance", s.Uniform(2.0, 8.0)); }},
    {"distance-swing", "uniform 0 .. 2 m",
     [](Stream &s, Dive *d) { d->Set("distance-swing", s.Uniform(0.0, 2.0)); }},
    {"backdrop", "open-water 45%, reef 40%, pool 15%",
     [](Stream &s, Dive *d) {
       static const char *const backdrops[] = {"open-water", "reef", "pool"};
       d->Set("backdrop", backdrops[s.Pick({0.45, 0.4, 0.15})]);
     }},
    {"depth", "uniform 2 .. 30 m; pool 1.5 .. 5 m",
     [](Stream &s, Dive *d) {
       d->Set("depth", IsPool(*d) ? s.Uniform(1.5, 5.0) : s.Uniform(2.0, 30.0));
     }},
    {"turbidity", "uniform 0 .. 1; pool 0 .. 0.15",
     [](Stream &s, Dive *d) {
       d->Set("turbidity", IsPool(*d) ? s.Uniform(0.0, 0.15) : s.Uniform(0.0, 1.0));
     }},
    {"coral", "fin-coloured sponges: reef 60%, open water 20%, pool never",
     [](Stream &s, Dive *d) {
       d->Set("coral", !IsPool(*d) && s.Chance(d->Get("backdrop") == "reef" ? 0.6 : 0.2));
     }},
    {"plant", "40% (not in a pool), swaying at uniform 0.2 .. 2.0 Hz",
     [](Stream &s, Dive *d) {
       NotInPool(s, d, "plant", 0.4);
       d->Set("plant-frequency", s.Uniform(0.2, 2.0));
     }},
    {"fish", "60% (not in a pool)", [](Stream &s, Dive *d) { NotInPool(s, d, "fish", 0.6); }},
    {"snow", "70% (not in a pool)", [](Stream &s, Dive *d) { NotInPool(s, d, "snow", 0.7); }},
    {"surge", "35%: the camera bobs at uniform 0.2 .. 0.6 Hz (swell)",
     [](Stream &s, Dive *d) {
       d->Set("surge", s.Chance(0.35));
       d->Set("surge-frequency", s.Uniform(0.2, 0.6));
     }},
    {"flicker", "35% (sunlight through waves; fades with depth)",
     [](Stream &s, Dive *d) { d->Set("flicker", s.Chance(0.35)); }},
    {"caustics", "60% (fade with depth)",
     [](Stream &s, Dive *d) { d->Set("caustics", s.Chance(0.6)); }},
    {"noise", "80%: sensor noise", [](Stream &s, Dive *d) { d->Set("noise", s.Chance(0.8)); }},
    {"blocking", "25%: codec blocking (a compressed ROV feed)",
     [](Stream &s, Dive *d) { d->Set("blocking", s.Chance(0.25)); }},
    {"resolution",
     "height uniform 240 .. 1080 (even), aspect 4:3, 3:2, 16:10 or 16:9, width even and "
     "clamped to 320 .. 1920",
     [](Stream &s, Dive *d) {
       static const double aspects[] = {4.0 / 3.0, 3.0 / 2.0, 16.0 / 10.0, 16.0 / 9.0};
       d->height = 2 * s.Integer(120, 540);
       const double aspect = aspects[s.Integer(0, 3)];
       const int width = 2 * int(std::lround(d->height * aspect / 2.0));
       d->width = width < 320 ? 320 : (width > 1920 ? 1920 : width);
     }},
    {"framerate", "F uniform 10 .. 60 fps; 25%: F*1000/1001 (the NTSC rates)",
     [](Stream &s, Dive *d) {
       const int f = s.Integer(10, 60);
       const bool ntsc = s.Chance(0.25);
       d->fps_n = ntsc ? f * 1000 : f;
       d->fps_d = ntsc ? 1001 : 1;
     }},
};

}  // namespace

uint64_t Stream::Next() {
  state_ += kGolden;
  return Mix(state_);
}

double Stream::Uniform(double lo, double hi) {
  return lo + (hi - lo) * double(Next() >> 11) * 0x1.0p-53;
}

int Stream::Integer(int lo, int hi) {
  return lo + int(Next() % uint64_t(hi - lo + 1));
}

bool Stream::Chance(double p) {
  return Uniform(0.0, 1.0) < p;
}

int Stream::Pick(const std::vector<double> &weights) {
  double total = 0;
  for (double w : weights)
    total += w;
  double u = Uniform(0.0, total);
  for (size_t i = 0; i + 1 < weights.size(); i++) {
    if (u < weights[i])
      return int(i);
    u -= weights[i];
  }
  return int(weights.size()) - 1;
}

void Dive::Set(const std::string &name, const std::string &value) {
  for (auto &p : properties) {
    if (p.first == name) {
      p.second = value;
      return;
    }
  }
  properties.emplace_back(name, value);
}

void Dive::Set(const std::string &name, double value) {
  char buf[32];
  snprintf(buf, sizeof buf, "%.2f", value);
  Set(name, std::string(buf));
}

void Dive::Set(const std::string &name, bool value) {
  Set(name, std::string(value ? "true" : "false"));
}

std::string Dive::Get(const std::string &name) const {
  for (const auto &p : properties)
    if (p.first == name)
      return p.second;
  return "";
}

std::string Dive::Properties() const {
  std::string s;
  for (const auto &p : properties)
    s += (s.empty() ? "" : " ") + p.first + "=" + p.second;
  return s;
}

std::string Dive::Caps() const {
  return "video/x-raw,width=" + std::to_string(width) + ",height=" + std::to_string(height) +
         ",framerate=" + std::to_string(fps_n) + "/" + std::to_string(fps_d);
}

const std::vector<Dimension> &Dimensions() {
  return kDimensions;
}

Dive Draw(uint64_t master_seed, int index) {
  Dive d;
  d.index = index;
  const uint64_t dive_seed = Mix(master_seed + kGolden * (uint64_t(index) + 1));
  for (const Dimension &dim : kDimensions) {
    Stream s(Mix(dive_seed ^ Fnv1a(dim.name)));
    dim.draw(s, &d);
  }
  d.seconds = kSeconds;
  d.frames = int(std::lround(kSeconds * d.fps_n / d.fps_d));
  return d;
}

}  // namespace random_dives
