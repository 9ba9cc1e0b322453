#include "fcomb/vk/queries.hpp"

#include "fcomb/vk/error.hpp"

#include <string>

namespace fcomb::vk {

TimestampQueries::TimestampQueries(const Device& device, uint32_t count)
    : device_(device.handle()),
      count_(count),
      period_ns_(device.timestamp_period()),
      reset_fn_(device.reset_query_pool_fn()) {
  const uint32_t bits = device.timestamp_valid_bits();
  if (bits == 0) {
    throw Error("TimestampQueries: queue family " + std::to_string(device.queue_family()) + " of '" +
                device.info().name + "' has timestampValidBits = 0 (no timestamps)");
  }
  if (count == 0) {
    throw Error("TimestampQueries: count must be > 0");
  }
  mask_ = bits >= 64 ? ~uint64_t{0} : (uint64_t{1} << bits) - 1;

  VkQueryPoolCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO;
  info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  info.queryCount = count;
  VkQueryPool pool = VK_NULL_HANDLE;
  check(vkCreateQueryPool(device_, &info, nullptr, &pool), "vkCreateQueryPool");
  pool_ = make_device_handle<VkQueryPool, vkDestroyQueryPool>(device_, pool);
}

void TimestampQueries::reset(VkCommandBuffer cb) const { vkCmdResetQueryPool(cb, handle(), 0, count_); }

void TimestampQueries::reset_host() const {
  if (reset_fn_ == nullptr) {
    throw Error("TimestampQueries::reset_host: device created without hostQueryReset");
  }
  reset_fn_(device_, handle(), 0, count_);
}

void TimestampQueries::write(VkCommandBuffer cb, uint32_t index, VkPipelineStageFlagBits stage) const {
  if (index >= count_) {
    throw Error("TimestampQueries::write: index " + std::to_string(index) + " >= count " + std::to_string(count_));
  }
  vkCmdWriteTimestamp(cb, stage, handle(), index);
}

std::vector<uint64_t> TimestampQueries::read_ticks() const {
  std::vector<uint64_t> ticks(count_);
  // No WAIT_BIT: a query that was never written would block forever. Callers read after a fence wait,
  // so every written query is already available.
  const VkResult r = vkGetQueryPoolResults(device_, handle(), 0, count_, ticks.size() * sizeof(uint64_t), ticks.data(),
                                           sizeof(uint64_t), VK_QUERY_RESULT_64_BIT);
  if (r == VK_NOT_READY) {
    throw Error(
        "vkGetQueryPoolResults failed: VK_NOT_READY (a timestamp was not written, or its submission "
        "has not completed)",
        r);
  }
  check(r, "vkGetQueryPoolResults");
  for (auto& t : ticks) t &= mask_;  // bits above timestampValidBits are undefined
  return ticks;
}

double TimestampQueries::elapsed_ns(const std::vector<uint64_t>& ticks, uint32_t from, uint32_t to) const {
  if (from >= ticks.size() || to >= ticks.size()) {
    throw Error("TimestampQueries::elapsed_ns: query index out of range");
  }
  const uint64_t delta = (ticks[to] - ticks[from]) & mask_;  // one counter wrap is harmless
  return static_cast<double>(delta) * period_ns_;
}

std::vector<double> TimestampQueries::read_ns() const {
  const auto ticks = read_ticks();
  std::vector<double> out(ticks.size());
  for (uint32_t i = 0; i < ticks.size(); ++i) out[i] = elapsed_ns(ticks, 0, i);
  return out;
}

}  // namespace fcomb::vk
