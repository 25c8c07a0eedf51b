/* The PRNG (core.h): splitmix64 to seed, xoshiro256** to draw (prng.di.unimi.it, public domain
 * reference code by Sebastiano Vigna and David Blackman); and FNV-1a 64, the one hash. */
#include "core.h"

#include <stdint.h>

uint64_t px_splitmix64(uint64_t *state) {
  uint64_t z = (*state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

void px_rng_seed(px_rng *g, uint64_t seed) {
  uint64_t sm = seed;
  for (int i = 0; i < 4; i++)
    g->s[i] = px_splitmix64(&sm);
}

static uint64_t rotl(uint64_t x, int k) {
  return (x << k) | (x >> (64 - k));
}

uint64_t px_rng_next(px_rng *g) {
  uint64_t *s = g->s;
  const uint64_t result = rotl(s[1] * 5, 7) * 9;
  const uint64_t t = s[1] << 17;
  s[2] ^= s[0];
  s[3] ^= s[1];
  s[1] ^= s[2];
  s[0] ^= s[3];
  s[2] ^= t;
  s[3] = rotl(s[3], 45);
  return result;
}

double px_rng_unit(px_rng *g) {
  return (double)(px_rng_next(g) >> 11) * 0x1.0p-53;
}

/* rejection of the top partial block: every residue equally likely */
uint64_t px_rng_below(px_rng *g, uint64_t n) {
  if (n <= 1) return 0;
  uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  uint64_t x;
  do
    x = px_rng_next(g);
  while (x >= limit);
  return x % n;
}

/* Fisher-Yates, from the last element down */
void px_rng_permute(px_rng *g, int *a, int n) {
  for (int i = 0; i < n; i++)
    a[i] = i;
  for (int i = n - 1; i > 0; i--) {
    int j = (int)px_rng_below(g, (uint64_t)i + 1);
    int t = a[i];
    a[i] = a[j];
    a[j] = t;
  }
}

uint64_t px_fnv1a64(uint64_t h, const void *data, size_t n) {
  const unsigned char *b = data;
  for (size_t i = 0; i < n; i++)
    h = (h ^ b[i]) * 0x100000001b3ULL;
  return h;
}
