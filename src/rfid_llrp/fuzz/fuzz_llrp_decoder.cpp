// libFuzzer target: the reader-side decoders on arbitrary bytes (a reader or anything on port 5084 may
// send anything). The input is a TCP stream: the framer cuts it into messages and each is given to the
// decoder of its type, exactly as the client does. The only allowed refusal is a DecodeError; a crash, a
// sanitizer report, another exception or a decoded value outside its documented range is a finding.
#include "rfid_llrp/ClientMessages.h"
#include "rfid_llrp/LlrpTypes.h"
#include "rfid_llrp/Message.h"
#include "rfid_llrp/ReaderMessages.h"
#include "rfid_llrp/RoundAssembler.h"

#include <cmath>
#include <cstdlib>

using namespace rfid_llrp;

namespace {
void decodeOne(const Message& m, RoundAssembler& assembler, std::vector<Round>& rounds) {
  switch (m.type) {
    case msg::kRoAccessReport: {
      const RoAccessReport r = decodeRoAccessReport(m);
      for (const TagReport& t : r.tags) {
        if (t.epc.size() != (std::size_t(t.epc_bits) + 7) / 8) std::abort();
        if (t.has_impinj_phase && t.impinj_phase > 4095) std::abort();
        const RoundRead rr = toRoundRead(t, {}, 1);
        if (rr.epc.size() != 2 * t.epc.size()) std::abort();
        if (!std::isnan(rr.phase_rad) && !(rr.phase_rad >= 0.0 && rr.phase_rad < 2.0 * M_PI)) std::abort();
      }
      assembler.onReport(r, 0.0, rounds);
      break;
    }
    case msg::kReaderEventNotification: {
      const ReaderEvent e = decodeReaderEvent(m);
      if (e.aispec_event == 0) assembler.onAiSpecEnd(e.timestamp_us, e.utc, 0.0, rounds);
      break;
    }
    case msg::kGetReaderCapabilitiesResponse: {
      const ReaderCapabilities c = decodeCapabilities(m);
      for (std::uint16_t i = 0; i < 70; ++i) {
        const double f = c.frequency.frequencyHz(i, 1);
        if (!(f >= 0.0) || !std::isfinite(f)) std::abort();
      }
      break;
    }
    case msg::kCustomMessage: {
      LlrpStatus s;
      decodeImpinjEnableExtensionsResponse(m, s);
      break;
    }
    case msg::kSetReaderConfig: decodeSetReaderConfig(m); break;  // the simulated reader's decoders too
    case msg::kAddRoSpec: decodeAddRoSpec(m); break;
    default: decodeStatusResponse(m); break;
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  MessageFramer framer;
  framer.append(data, size);
  RoundAssembler assembler;
  std::vector<Round> rounds;
  Message m;
  for (;;) {
    try {
      if (!framer.next(m)) break;
    } catch (const DecodeError&) {
      break;  // the stream is out of sync: the client drops the connection
    }
    try {
      decodeOne(m, assembler, rounds);
    } catch (const DecodeError&) {
      // refused: skipped, as the client does
    }
  }
  return 0;
}
