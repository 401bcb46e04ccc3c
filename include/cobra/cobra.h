/* cobra: the stable C ABI (C99). Opaque handles, status codes, no C++ types or exceptions across the boundary.
 *
 * Every function returns a cobra_status; on failure cobra_last_error() gives a message naming the problem, kept per
 * thread until that thread's next failing call. Memory the library hands out (encoded streams) is released with
 * cobra_free.
 *
 * Thread safety: independent handles may be used from any threads. On one cobra_decoder, every call except
 * cobra_decoder_close and cobra_decoder_set_threads may run concurrently (e.g. threads decoding different frames); a
 * cobra_stream_decoder is used by one thread at a time. */
#ifndef COBRA_H_
#define COBRA_H_

#include <stddef.h>
#include <stdint.h>

#define COBRA_VERSION_MAJOR 0
#define COBRA_VERSION_MINOR 1
#define COBRA_VERSION_PATCH 0
#define COBRA_VERSION_NUMBER (COBRA_VERSION_MAJOR * 10000 + COBRA_VERSION_MINOR * 100 + COBRA_VERSION_PATCH)

#if defined(_WIN32)
#define COBRA_API __declspec(dllexport)
#else
#define COBRA_API __attribute__((visibility("default")))
#endif

#ifdef __cplusplus
extern "C" {
#endif

typedef enum cobra_status {
  COBRA_OK = 0,
  COBRA_ERROR_INVALID_ARGUMENT = 1,
  COBRA_ERROR_IO = 2,
  COBRA_ERROR_BAD_INPUT = 3,
  COBRA_ERROR_NOT_COBRA = 4,
  COBRA_ERROR_UNSUPPORTED_VERSION = 5,
  COBRA_ERROR_CORRUPT = 6,
  COBRA_ERROR_LIMIT = 7,
  COBRA_ERROR_INTERNAL = 8,
  COBRA_ERROR_OUT_OF_MEMORY = 9
} cobra_status;

/* Runtime version, COBRA_VERSION_NUMBER of the library actually linked. */
COBRA_API unsigned cobra_version(void);
COBRA_API const char* cobra_version_string(void);
/* Stable lowercase name of a status, e.g. "corrupt stream". */
COBRA_API const char* cobra_status_name(cobra_status status);
/* Message of this thread's last failing call ("" if none). */
COBRA_API const char* cobra_last_error(void);
COBRA_API void cobra_free(void* pointer);

/* ---- encoding ---- */

/* struct_size lets later versions add fields without breaking callers: cobra_encode_options_init sets it. */
/* One target (the first non-zero of target_max_error, target_bpfv, target_bytes, else target_kg) and the knobs;
 * the encoder finds the lowest-rate knobs left at 0 that meet the target (for a size, the lowest error that fits). */
typedef struct cobra_encode_options {
  uint32_t struct_size;
  double target_kg;        /* KG error at most this (default 0.15) */
  double target_max_error; /* no vertex further than this from its input, scene units; 0 = unused */
  double target_bpfv;      /* bits per frame per vertex at most; 0 = unused */
  uint64_t target_bytes;   /* stream size at most; 0 = unused */
  uint32_t bases;          /* N_B, 0 = chosen by the encoder */
  double coefficient_step; /* scene units, 0 = chosen */
  double basis_step;       /* COBRA's Q, 0 = chosen */
  uint32_t threads;        /* threads the encoder may use, 0 = one per core (a later field: older callers get 0) */
  uint32_t clusters;       /* vertex clusters, each with its own PCA: 0 = chosen by the encoder, 1 = none, N = up to N
                              (a later field: older callers get 0) */
} cobra_encode_options;

COBRA_API void cobra_encode_options_init(cobra_encode_options* options);

/* What the encoder's own reconstruction measures (the decoder reproduces it bit for bit). */
typedef struct cobra_encode_report {
  size_t bytes;
  double bpfv;
  double kg_error;
  double max_error;
  uint32_t bases;
  double coefficient_step;
  double basis_step;
} cobra_encode_report;

/* positions: frames * vertices * 3 floats, frame-major (xyz of vertex 0 of frame 0 first); triangles: triangle_count * 3
 * vertex indices. On success *stream (free with cobra_free) holds *stream_size bytes. options and report may be NULL. */
COBRA_API cobra_status cobra_encode(const float* positions, uint32_t frames, uint32_t vertices,
                                    const uint32_t* triangles, uint32_t triangle_count,
                                    const cobra_encode_options* options, uint8_t** stream, size_t* stream_size,
                                    cobra_encode_report* report);

/* ---- encoding on several machines: ranges of frames, joined ---- */

/* The whole animation, as a range's encode must know it (its frame count; the sum, in frame order, of the frames'
 * centroid spreads from cobra_scan_file; the bounding box of every position). frames = 0: the range is the whole. */
typedef struct cobra_whole_animation {
  uint32_t frames;
  double spread;
  double box_min[3], box_max[3];
} cobra_whole_animation;

typedef struct cobra_frame_range {
  uint32_t first_frame, frames;
} cobra_frame_range;

/* The windows the encoder cuts an animation into (clips_path, a clip table file, or NULL): encoded apart as ranges
 * with the whole's statistics and joined, they give the whole encode's stream byte for byte. Fills at most
 * `capacity` ranges and sets *count to how many there are. */
COBRA_API cobra_status cobra_encode_windows(uint32_t frames, uint32_t vertices, const char* clips_path,
                                            cobra_frame_range* windows, size_t capacity, size_t* count);
/* Frames and vertices of a PC2 or MDD file, from its header. */
COBRA_API cobra_status cobra_point_cache_info(const char* path, uint32_t* frames, uint32_t* vertices);
/* Per frame of [first, first + count) of a PC2 or MDD file its centroid spread (count doubles into spreads), and the
 * range's bounding box (box: min x, y, z, max x, y, z). Reads only those frames. */
COBRA_API cobra_status cobra_scan_file(const char* path, uint32_t first, uint32_t count, double* spreads, double* box);
/* The same of `frames` frames in memory (frame-major xyz floats). */
COBRA_API cobra_status cobra_scan_positions(const float* positions, uint32_t frames, uint32_t vertices,
                                            double* spreads, double* box);
/* Encodes frames [first, first + count) (count 0: all) of a PC2 or MDD file, its triangles (and texture coordinates)
 * from mesh_path, its clips from clips_path (a table of the whole file, or NULL), KG relative to `whole` (NULL: the
 * range itself). */
COBRA_API cobra_status cobra_encode_file(const char* path, const char* mesh_path, const char* clips_path,
                                         uint32_t first, uint32_t count, const cobra_whole_animation* whole,
                                         const cobra_encode_options* options, uint8_t** stream, size_t* stream_size,
                                         cobra_encode_report* report);
/* As cobra_encode, the positions being a range of a longer animation described by `whole` (NULL: none). */
COBRA_API cobra_status cobra_encode_range(const float* positions, uint32_t frames, uint32_t vertices,
                                          const uint32_t* triangles, uint32_t triangle_count,
                                          const cobra_whole_animation* whole, const cobra_encode_options* options,
                                          uint8_t** stream, size_t* stream_size, cobra_encode_report* report);
/* Joins `count` streams of one mesh end to end (see cobra/join.hpp); *joined is freed with cobra_free. */
COBRA_API cobra_status cobra_join(const uint8_t* const* streams, const size_t* sizes, size_t count, uint8_t** joined,
                                  size_t* joined_size);

/* ---- decoding ---- */

typedef struct cobra_decoder cobra_decoder;

typedef struct cobra_stream_info {
  uint32_t frames, vertices, triangles, bases, segments;
  float start_frame, sample_rate;
} cobra_stream_info;

/* Opens and verifies a stream (copied: the caller's buffer may be freed afterwards). */
COBRA_API cobra_status cobra_decoder_open(const uint8_t* data, size_t size, cobra_decoder** decoder);
/* The same, decoding the coefficient lanes on `threads` threads (0 = every core), which then stay set for the frame
 * calls as cobra_decoder_set_threads; the decoded frames do not depend on them. */
COBRA_API cobra_status cobra_decoder_open_threads(const uint8_t* data, size_t size, int threads,
                                                  cobra_decoder** decoder);
COBRA_API cobra_status cobra_decoder_open_file(const char* path, cobra_decoder** decoder);
COBRA_API void cobra_decoder_close(cobra_decoder* decoder);
COBRA_API cobra_status cobra_decoder_info(const cobra_decoder* decoder, cobra_stream_info* info);
/* triangle_count * 3 indices into out; capacity counts uint32_t values. */
COBRA_API cobra_status cobra_decoder_triangles(const cobra_decoder* decoder, uint32_t* out, size_t capacity);
/* Frame `frame` (vertices * 3 floats) at O(N_B * V), without decoding other frames. max_bases 0 = all; fewer is a
 * cheaper, coarser preview. capacity counts floats. */
COBRA_API cobra_status cobra_decoder_frame(const cobra_decoder* decoder, uint32_t frame, uint32_t max_bases, float* out,
                                           size_t capacity);
/* Threads for the frame calls (default 1, 0 = every core; the output does not depend on it). Not concurrently with
 * other calls on this decoder. */
COBRA_API cobra_status cobra_decoder_set_threads(cobra_decoder* decoder, int threads);
/* Frames [first, first + count) into out (count * vertices * 3 floats). */
COBRA_API cobra_status cobra_decoder_frames(const cobra_decoder* decoder, uint32_t first, uint32_t count,
                                            uint32_t max_bases, float* out, size_t capacity);

/* The decoded PCA model of one temporal segment, for t = B c + m on the GPU. Pointers stay valid until close. */
typedef struct cobra_segment {
  uint32_t first_frame, frames, bases;
  /* Floats, exactly what the decoder evaluates: position = means + sum_i basis * coefficients, in order of i. */
  const float* basis;        /* 3 * frames x bases, column-major (rows x_1..x_F, y_1..y_F, z_1..z_F), scaled by the
                                coefficient step */
  const float* means;        /* 3 * frames */
  const float* coefficients; /* bases x vertices, row-major, integer-valued */
} cobra_segment;

COBRA_API cobra_status cobra_decoder_segment(const cobra_decoder* decoder, uint32_t index, cobra_segment* segment);
/* The frames of a segment, without making its model's view as cobra_decoder_segment does on its first call. */
COBRA_API cobra_status cobra_decoder_segment_range(const cobra_decoder* decoder, uint32_t index,
                                                   cobra_frame_range* range);
/* How many leading columns of the segment's model a preview of max_bases basis vectors evaluates with, as
 * cobra_decoder_frames does with max_bases: min(max_bases, bases) for a segment without vertex clusters; with them a
 * means column per cluster and each cluster's first max_bases vectors. */
COBRA_API cobra_status cobra_decoder_preview_columns(const cobra_decoder* decoder, uint32_t index, uint32_t max_bases,
                                                     uint32_t* columns);

/* A segment's vertex clusters, each its own PCA model over some of the mesh's vertices (a segment without clusters
 * has one, of every vertex): what cobra_decoder_frames evaluates, model by model, without cobra_segment's zero
 * columns, for a renderer that uploads each vertex's own coefficients only. Pointers stay valid until close. */
typedef struct cobra_cluster {
  uint32_t vertices, bases;
  const uint32_t* vertex;    /* the mesh vertex of each of the cluster's, ascending; NULL: vertex i is i */
  const float* basis;        /* 3 * frames x bases, as cobra_segment's */
  const float* means;        /* 3 * frames */
  const float* coefficients; /* bases x vertices (the cluster's), row-major, integer-valued */
} cobra_cluster;

COBRA_API cobra_status cobra_decoder_cluster_count(const cobra_decoder* decoder, uint32_t segment, uint32_t* count);
COBRA_API cobra_status cobra_decoder_cluster(const cobra_decoder* decoder, uint32_t segment, uint32_t index,
                                             cobra_cluster* cluster);

/* A named run of frames. A stream without a clip table has none (its frames are one unnamed clip). Decode a clip
 * with cobra_decoder_frames(decoder, clip.first_frame, clip.frames, ...). */
typedef struct cobra_clip {
  const char* name; /* UTF-8, NUL-terminated; valid until the decoder is closed */
  uint32_t first_frame, frames;
  float frame_rate; /* frames per second, 0 when unknown */
} cobra_clip;

COBRA_API cobra_status cobra_decoder_clip_count(const cobra_decoder* decoder, uint32_t* count);
COBRA_API cobra_status cobra_decoder_clip(const cobra_decoder* decoder, uint32_t index, cobra_clip* clip);
/* The index of the clip called `name` (or whose index `name` spells); COBRA_ERROR_INVALID_ARGUMENT if none. */
COBRA_API cobra_status cobra_decoder_find_clip(const cobra_decoder* decoder, const char* name, uint32_t* index);

/* Static per-vertex attributes, when the stream carries them (a glTF or textured OBJ source): texture coordinate
 * set `set` (2 floats per vertex), COLOR_0 (4, RGBA) or rest-pose normals (3). COBRA_ERROR_INVALID_ARGUMENT if the
 * stream has no such attribute; capacity counts floats. */
typedef enum cobra_attribute { COBRA_ATTRIBUTE_TEXCOORD = 0, COBRA_ATTRIBUTE_COLOR = 1, COBRA_ATTRIBUTE_NORMAL = 2 } cobra_attribute;
COBRA_API cobra_status cobra_decoder_texcoord_sets(const cobra_decoder* decoder, uint32_t* sets);
COBRA_API cobra_status cobra_decoder_attribute(const cobra_decoder* decoder, cobra_attribute attribute, uint32_t set,
                                               float* out, size_t capacity);

/* ---- streaming playback: one temporal segment held at a time ---- */

/* Reads the stream at offsets instead of holding it: the head, the connectivity and the section index on open, then a
 * segment's sections when a frame of it is first asked for; that segment replaces the one held before. Memory: the
 * triangles and one segment's model. Not thread-safe: one handle per thread. */
typedef struct cobra_stream_decoder cobra_stream_decoder;

/* A caller's byte source (a network range request, an archive member): `size` bytes at `offset` into out; return 0 on
 * success, non-zero on failure. */
typedef int (*cobra_read_callback)(void* user, uint64_t offset, size_t size, uint8_t* out);

COBRA_API cobra_status cobra_stream_decoder_open_file(const char* path, cobra_stream_decoder** decoder);
/* `stream_size` is the stream's length in bytes; `user` is passed to every read. */
COBRA_API cobra_status cobra_stream_decoder_open_reader(cobra_read_callback read, void* user, uint64_t stream_size,
                                                        cobra_stream_decoder** decoder);
COBRA_API void cobra_stream_decoder_close(cobra_stream_decoder* decoder);
COBRA_API cobra_status cobra_stream_decoder_info(const cobra_stream_decoder* decoder, cobra_stream_info* info);
COBRA_API cobra_status cobra_stream_decoder_triangles(const cobra_stream_decoder* decoder, uint32_t* out,
                                                      size_t capacity);
/* As cobra_decoder_frames; loads the segments the range touches in turn. */
COBRA_API cobra_status cobra_stream_decoder_frames(cobra_stream_decoder* decoder, uint32_t first, uint32_t count,
                                                   uint32_t max_bases, float* out, size_t capacity);
/* Loads segment `index`; its pointers stay valid until another segment is loaded or the handle is closed. */
COBRA_API cobra_status cobra_stream_decoder_segment(cobra_stream_decoder* decoder, uint32_t index,
                                                    cobra_segment* segment);
/* Loads segment `segment`; its clusters' pointers stay valid until another segment is loaded or the handle closed. */
COBRA_API cobra_status cobra_stream_decoder_cluster_count(cobra_stream_decoder* decoder, uint32_t segment,
                                                          uint32_t* count);
COBRA_API cobra_status cobra_stream_decoder_cluster(cobra_stream_decoder* decoder, uint32_t segment, uint32_t index,
                                                    cobra_cluster* cluster);
COBRA_API cobra_status cobra_stream_decoder_set_threads(cobra_stream_decoder* decoder, int threads);
COBRA_API cobra_status cobra_stream_decoder_clip_count(const cobra_stream_decoder* decoder, uint32_t* count);
COBRA_API cobra_status cobra_stream_decoder_clip(const cobra_stream_decoder* decoder, uint32_t index, cobra_clip* clip);
COBRA_API cobra_status cobra_stream_decoder_find_clip(const cobra_stream_decoder* decoder, const char* name,
                                                      uint32_t* index);

#ifdef __cplusplus
}
#endif

#endif /* COBRA_H_ */
