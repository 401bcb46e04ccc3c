#include "coders/clusters/cluster_labels.hpp"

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
  RangeEncoder coder;
  std::vector<uint8_t> copy = labels;
  code_labels(coder, copy.data(), count, mesh_plan);
  out.put_blob(coder.finish());
}

std::vector<uint8_t> decode_cluster_labels(const ByteReader& blob, uint32_t count, const TraversalPlan& mesh_plan,
                                           uint32_t vertices) {
  if (count < 2) blob.fail("labels of fewer than two clusters");
  if (count > vertices) blob.fail(std::to_string(count) + " clusters of " + std::to_string(vertices) + " vertices");
  if (mesh_plan.order.size() != vertices) blob.fail("traversal and vertex counts differ");
  RangeDecoder coder(blob.cursor(), blob.remaining());
  std::vector<uint8_t> labels(vertices, 0);
  code_labels(coder, labels.data(), count, mesh_plan);
  if (coder.overran()) blob.fail("cluster labels are cut short");
  std::vector<uint32_t> members(count, 0);
  for (uint8_t l : labels) {
    if (l >= count) blob.fail("cluster label out of range");
    ++members[l];
  }
  for (uint32_t k = 0; k < count; ++k)
    if (!members[k]) blob.fail("cluster " + std::to_string(k) + " has no vertex");
  return labels;
}

}  // namespace cobra
