#include "coders/clusters/cluster_labels.hpp"

#include "coders/clusters/cluster_layout.hpp"
#include "coders/entropy/adaptive_integer.hpp"

namespace cobra {
namespace {

// Labels in traversal order: with an encoder `labels` is read, with a decoder written.
template <class Coder>
void code_labels(Coder& coder, uint8_t* labels, uint32_t count, const TraversalPlan& plan) {
  AdaptiveBit same[2];
  IntegerContexts other;
  uint32_t previous = 0;
  for (size_t s = 0; s < plan.order.size(); ++s) {
    const uint32_t v = plan.order[s];
    const bool referenced = plan.ref_begin[s + 1] > plan.ref_begin[s];
    const uint32_t reference = referenced ? labels[plan.refs[plan.ref_begin[s]]] : previous;
    uint32_t label = labels[v];
    if (coder.code(same[referenced], label != reference)) {
      // Among the other count - 1 clusters, in order.
      const uint32_t coded = code_unsigned(coder, other, label - (label > reference));
      label = coded + (coded >= reference);
      if (label >= count) label = count;  // only a decoder's garbage: refused by the caller
    } else {
      label = reference;
    }
    labels[v] = uint8_t(label < 255 ? label : 255);
    previous = label;
  }
}

}  // namespace

void encode_cluster_labels(const std::vector<uint8_t>& labels, uint32_t count, const TraversalPlan& mesh_plan,
                           ByteWriter& out) {
  out.put_varint(count);
  RangeEncoder coder;
  std::vector<uint8_t> copy = labels;
  code_labels(coder, copy.data(), count, mesh_plan);
  out.put_blob(coder.finish());
}

std::vector<uint8_t> decode_cluster_labels(ByteReader& in, const TraversalPlan& mesh_plan, uint32_t vertices,
                                           uint32_t* count) {
  const uint64_t n = in.get_count(kMaxClusters, "cluster count");
  if (n < 2) in.fail("labels of fewer than two clusters");
  if (n > vertices) in.fail(std::to_string(n) + " clusters of " + std::to_string(vertices) + " vertices");
  if (mesh_plan.order.size() != vertices) in.fail("traversal and vertex counts differ");
  ByteReader blob = in.get_blob("cluster labels");
  RangeDecoder coder(blob.cursor(), blob.remaining());
  std::vector<uint8_t> labels(vertices, 0);
  code_labels(coder, labels.data(), uint32_t(n), mesh_plan);
  if (coder.overran()) in.fail("cluster labels are cut short");
  std::vector<uint32_t> members(size_t(n), 0);
  for (uint8_t l : labels) {
    if (l >= n) in.fail("cluster label out of range");
    ++members[l];
  }
  for (uint32_t k = 0; k < n; ++k)
    if (!members[k]) in.fail("cluster " + std::to_string(k) + " has no vertex");
  *count = uint32_t(n);
  return labels;
}

}  // namespace cobra
