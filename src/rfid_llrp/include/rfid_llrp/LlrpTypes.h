// Numbers of the LLRP standard that this driver uses (EPCglobal LLRP 1.0.1 / 1.1, message and parameter
// type tables) and of Impinj's published LLRP extensions (vendor 25882, Octane LTK definitions).
#pragma once

#include <cstddef>
#include <cstdint>

namespace rfid_llrp {

// Protocol version in the message header: 1 = LLRP 1.0.1, which LLRP 1.1 readers also speak until a
// SET_PROTOCOL_VERSION (never sent by this driver).
constexpr std::uint8_t kProtocolVersion = 1;
constexpr std::uint16_t kDefaultPort = 5084;
constexpr std::uint32_t kImpinjVendor = 25882;

namespace msg {
constexpr std::uint16_t kGetReaderCapabilities = 1;
constexpr std::uint16_t kGetReaderConfig = 2;
constexpr std::uint16_t kSetReaderConfig = 3;
constexpr std::uint16_t kCloseConnectionResponse = 4;
constexpr std::uint16_t kGetReaderCapabilitiesResponse = 11;
constexpr std::uint16_t kGetReaderConfigResponse = 12;
constexpr std::uint16_t kSetReaderConfigResponse = 13;
constexpr std::uint16_t kCloseConnection = 14;
constexpr std::uint16_t kAddRoSpec = 20;
constexpr std::uint16_t kDeleteRoSpec = 21;
constexpr std::uint16_t kStartRoSpec = 22;
constexpr std::uint16_t kStopRoSpec = 23;
constexpr std::uint16_t kEnableRoSpec = 24;
constexpr std::uint16_t kDisableRoSpec = 25;
constexpr std::uint16_t kGetRoSpecs = 26;
constexpr std::uint16_t kAddRoSpecResponse = 30;
constexpr std::uint16_t kDeleteRoSpecResponse = 31;
constexpr std::uint16_t kStartRoSpecResponse = 32;
constexpr std::uint16_t kStopRoSpecResponse = 33;
constexpr std::uint16_t kEnableRoSpecResponse = 34;
constexpr std::uint16_t kDisableRoSpecResponse = 35;
constexpr std::uint16_t kGetRoSpecsResponse = 36;
constexpr std::uint16_t kAddAccessSpec = 40;
constexpr std::uint16_t kDeleteAccessSpec = 41;
constexpr std::uint16_t kEnableAccessSpec = 42;
constexpr std::uint16_t kDisableAccessSpec = 43;
constexpr std::uint16_t kGetAccessSpecs = 44;
constexpr std::uint16_t kAddAccessSpecResponse = 50;
constexpr std::uint16_t kDeleteAccessSpecResponse = 51;
constexpr std::uint16_t kEnableAccessSpecResponse = 52;
constexpr std::uint16_t kDisableAccessSpecResponse = 53;
constexpr std::uint16_t kGetAccessSpecsResponse = 54;
constexpr std::uint16_t kGetReport = 60;
constexpr std::uint16_t kRoAccessReport = 61;
constexpr std::uint16_t kKeepalive = 62;
constexpr std::uint16_t kReaderEventNotification = 63;
constexpr std::uint16_t kEnableEventsAndReports = 64;
constexpr std::uint16_t kKeepaliveAck = 72;
constexpr std::uint16_t kErrorMessage = 100;
constexpr std::uint16_t kCustomMessage = 1023;
// Impinj custom message subtypes.
constexpr std::uint8_t kImpinjEnableExtensions = 21;
constexpr std::uint8_t kImpinjEnableExtensionsResponse = 22;
}  // namespace msg

namespace param {
// TV parameters (type: value size in bytes after the type byte).
constexpr std::uint8_t kAntennaId = 1;                 // u16
constexpr std::uint8_t kFirstSeenTimestampUtc = 2;     // u64, microseconds since 1970-01-01 UTC
constexpr std::uint8_t kFirstSeenTimestampUptime = 3;  // u64, microseconds since the reader booted
constexpr std::uint8_t kLastSeenTimestampUtc = 4;      // u64
constexpr std::uint8_t kLastSeenTimestampUptime = 5;   // u64
constexpr std::uint8_t kPeakRssi = 6;                  // s8, dBm
constexpr std::uint8_t kChannelIndex = 7;              // u16, 1-based index into the hop / fixed table
constexpr std::uint8_t kTagSeenCount = 8;              // u16
constexpr std::uint8_t kRoSpecId = 9;                  // u32
constexpr std::uint8_t kInventoryParameterSpecId = 10; // u16
constexpr std::uint8_t kC1G2Crc = 11;                  // u16
constexpr std::uint8_t kC1G2Pc = 12;                   // u16
constexpr std::uint8_t kEpc96 = 13;                    // 12 bytes
constexpr std::uint8_t kSpecIndex = 14;                // u16
constexpr std::uint8_t kClientRequestOpSpecResult = 15;// u16
constexpr std::uint8_t kAccessSpecId = 16;             // u32
constexpr std::uint8_t kOpSpecId = 17;                 // u16
constexpr std::uint8_t kC1G2SingulationDetails = 18;   // u16 + u16
constexpr std::uint8_t kC1G2XpcW1 = 19;                // u16 (LLRP 1.1)
constexpr std::uint8_t kC1G2XpcW2 = 20;                // u16 (LLRP 1.1)
// Value size of a TV parameter, or 0 for a type the standard does not define (its length is unknown, so
// nothing after it can be decoded).
std::size_t tvValueSize(std::uint8_t type);

// TLV parameters.
constexpr std::uint16_t kUtcTimestamp = 128;
constexpr std::uint16_t kUptime = 129;
constexpr std::uint16_t kGeneralDeviceCapabilities = 137;
constexpr std::uint16_t kReceiveSensitivityTableEntry = 139;
constexpr std::uint16_t kPerAntennaAirProtocol = 140;
constexpr std::uint16_t kGpioCapabilities = 141;
constexpr std::uint16_t kLlrpCapabilities = 142;
constexpr std::uint16_t kRegulatoryCapabilities = 143;
constexpr std::uint16_t kUhfBandCapabilities = 144;
constexpr std::uint16_t kTransmitPowerLevelTableEntry = 145;
constexpr std::uint16_t kFrequencyInformation = 146;
constexpr std::uint16_t kFrequencyHopTable = 147;
constexpr std::uint16_t kFixedFrequencyTable = 148;
constexpr std::uint16_t kRoSpec = 177;
constexpr std::uint16_t kRoBoundarySpec = 178;
constexpr std::uint16_t kRoSpecStartTrigger = 179;
constexpr std::uint16_t kPeriodicTriggerValue = 180;
constexpr std::uint16_t kRoSpecStopTrigger = 182;
constexpr std::uint16_t kAiSpec = 183;
constexpr std::uint16_t kAiSpecStopTrigger = 184;
constexpr std::uint16_t kInventoryParameterSpec = 186;
constexpr std::uint16_t kKeepaliveSpec = 220;
constexpr std::uint16_t kAntennaConfiguration = 222;
constexpr std::uint16_t kRfReceiver = 223;
constexpr std::uint16_t kRfTransmitter = 224;
constexpr std::uint16_t kEventsAndReports = 226;
constexpr std::uint16_t kRoReportSpec = 237;
constexpr std::uint16_t kTagReportContentSelector = 238;
constexpr std::uint16_t kTagReportData = 240;
constexpr std::uint16_t kEpcData = 241;
constexpr std::uint16_t kReaderEventNotificationSpec = 244;
constexpr std::uint16_t kEventNotificationState = 245;
constexpr std::uint16_t kReaderEventNotificationData = 246;
constexpr std::uint16_t kRoSpecEvent = 249;
constexpr std::uint16_t kReaderExceptionEvent = 252;
constexpr std::uint16_t kAiSpecEvent = 254;
constexpr std::uint16_t kAntennaEvent = 255;
constexpr std::uint16_t kConnectionAttemptEvent = 256;
constexpr std::uint16_t kConnectionCloseEvent = 257;
constexpr std::uint16_t kLlrpStatus = 287;
constexpr std::uint16_t kFieldError = 288;
constexpr std::uint16_t kParameterError = 289;
constexpr std::uint16_t kC1G2InventoryCommand = 330;
constexpr std::uint16_t kC1G2SingulationControl = 336;
constexpr std::uint16_t kCustom = 1023;
// Impinj custom parameter subtypes (vendor 25882).
constexpr std::uint32_t kImpinjInventorySearchMode = 23;
constexpr std::uint32_t kImpinjTagReportContentSelector = 50;
constexpr std::uint32_t kImpinjEnableRfPhaseAngle = 52;
constexpr std::uint32_t kImpinjEnablePeakRssi = 53;
constexpr std::uint32_t kImpinjRfPhaseAngle = 56;  // u16, 0..4095 = 0..2 pi
constexpr std::uint32_t kImpinjPeakRssi = 57;      // s16, dBm x 100
}  // namespace param

// LLRPStatus codes (LLRP 1.0.1 Sect. 16.2.8.1).
namespace status {
constexpr std::uint16_t kSuccess = 0;
constexpr std::uint16_t kParameterError = 100;
constexpr std::uint16_t kFieldError = 101;
constexpr std::uint16_t kUnexpectedParameter = 102;
constexpr std::uint16_t kMissingParameter = 103;
constexpr std::uint16_t kUnknownParameter = 107;
constexpr std::uint16_t kUnsupportedMessage = 109;
constexpr std::uint16_t kUnsupportedVersion = 110;
constexpr std::uint16_t kUnsupportedParameter = 111;
constexpr std::uint16_t kInvalid = 300;       // A_Invalid
constexpr std::uint16_t kOutOfRange = 301;    // A_OutOfRange
constexpr std::uint16_t kDeviceError = 401;   // R_DeviceError
// "M_ParameterError" etc. for a code, "code <n>" for an unknown one.
const char* name(std::uint16_t code);
}  // namespace status

// Event types of EventNotificationState (which READER_EVENT_NOTIFICATIONs the reader sends).
namespace event {
constexpr std::uint16_t kHopping = 0;
constexpr std::uint16_t kGpi = 1;
constexpr std::uint16_t kRoSpec = 2;
constexpr std::uint16_t kReportBufferFillWarning = 3;
constexpr std::uint16_t kReaderException = 4;
constexpr std::uint16_t kRfSurvey = 5;
constexpr std::uint16_t kAiSpec = 6;
constexpr std::uint16_t kAiSpecWithSingulation = 7;
constexpr std::uint16_t kAntenna = 8;
}  // namespace event

}  // namespace rfid_llrp
