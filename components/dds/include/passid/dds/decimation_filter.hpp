// A DDS content filter that passes one sample in N by its seq (the first field of RobotState,
// TankState and ControllerStatus), registered in every passid participant so that the writer
// applies it: a decimated reader (a viewer) costs the 1 kHz loop one send in N.
#pragma once

#include <cstdint>
#include <fastdds/dds/topic/IContentFilterFactory.hpp>

namespace passid::dds {

/// The filter class name a ContentFilteredTopic names to be decimated (expression "every",
/// parameter N).
inline constexpr const char* kDecimationFilterClass = "PASSID_DECIMATE";

/// The factory every Participant registers (one per process).
eprosima::fastdds::dds::IContentFilterFactory& decimationFilterFactory();

/// The seq a serialized sample starts with (CDR, either byte order), or false when the payload
/// is too short or not plain CDR.
bool leadingSeq(const unsigned char* data, std::uint32_t length, std::uint64_t& seq);

}  // namespace passid::dds
