// The filter reads the seq from the payload without deserializing it: after the 4-byte
// encapsulation header (CDR_BE 0x0000 or CDR_LE 0x0001), an 8-byte-aligned uint64 at offset 0.
#include "passid/dds/decimation_filter.hpp"

#include <fastrtps/types/TypesBase.h>
#include <cstdlib>
#include <cstring>
#include <fastdds/dds/topic/IContentFilter.hpp>
#include <string>

namespace passid::dds {
namespace {

using eprosima::fastdds::dds::IContentFilter;
using eprosima::fastdds::dds::IContentFilterFactory;
using eprosima::fastdds::dds::TopicDataType;
using eprosima::fastrtps::types::ReturnCode_t;

struct EveryNth final : IContentFilter {
  std::uint64_t n = 1;
  bool evaluate(const SerializedPayload& payload, const FilterSampleInfo&,
                const GUID_t&) const override {
    std::uint64_t seq = 0;
    if (!leadingSeq(payload.data, payload.length, seq))
      return true;  // never hide what it cannot read
    return seq % n == 0;
  }
};

struct Factory final : IContentFilterFactory {
  ReturnCode_t create_content_filter(const char*, const char*, const TopicDataType*,
                                     const char* expression, const ParameterSeq& parameters,
                                     IContentFilter*& instance) override {
    // expression "every" (nullptr when only the parameters change), one parameter N >= 1
    if (expression != nullptr && std::string(expression) != "every")
      return ReturnCode_t::RETCODE_BAD_PARAMETER;
    if (parameters.length() != 1) return ReturnCode_t::RETCODE_BAD_PARAMETER;
    char* end = nullptr;
    const long n = std::strtol(parameters[0], &end, 10);
    if (end == parameters[0] || *end != '\0' || n < 1) return ReturnCode_t::RETCODE_BAD_PARAMETER;
    auto* filter = instance != nullptr ? static_cast<EveryNth*>(instance) : new EveryNth();
    filter->n = static_cast<std::uint64_t>(n);
    instance = filter;
    return ReturnCode_t::RETCODE_OK;
  }
  ReturnCode_t delete_content_filter(const char*, IContentFilter* instance) override {
    delete static_cast<EveryNth*>(instance);
    return ReturnCode_t::RETCODE_OK;
  }
};

}  // namespace

IContentFilterFactory& decimationFilterFactory() {
  static Factory factory;
  return factory;
}

bool leadingSeq(const unsigned char* data, std::uint32_t length, std::uint64_t& seq) {
  if (data == nullptr || length < 12 || data[0] != 0) return false;
  const bool little = data[1] == 1;
  if (!little && data[1] != 0) return false;  // not plain CDR (e.g. XCDR2, PL_CDR)
  seq = 0;
  for (int i = 0; i < 8; ++i) {
    const std::uint64_t byte = data[4 + (little ? i : 7 - i)];
    seq |= byte << (8 * i);
  }
  return true;
}

}  // namespace passid::dds
