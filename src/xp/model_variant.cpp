#include "xp/model_variant.h"

#include "core/error.h"
#include "env/observation.h"

namespace xpmarl {

const std::vector<ModelVariant>& allModelVariants() {
  static const std::vector<ModelVariant> all{ModelVariant::M1, ModelVariant::M2, ModelVariant::M3, ModelVariant::M4,
                                             ModelVariant::M5};
  return all;
}

ModelVariant parseModelVariant(const std::string& key) {
  for (ModelVariant v : allModelVariants())
    if (key == modelVariantKey(v)) return v;
  throw Error("unknown model '" + key + "' (known: m1, m2, m3, m4, m5)");
}

const char* modelVariantKey(ModelVariant v) {
  switch (v) {
    case ModelVariant::M1: return "m1";
    case ModelVariant::M2: return "m2";
    case ModelVariant::M3: return "m3";
    case ModelVariant::M4: return "m4";
    case ModelVariant::M5: return "m5";
  }
  return "?";
}

const char* modelVariantName(ModelVariant v) {
  switch (v) {
    case ModelVariant::M1: return "M1 XP-MARL";
    case ModelVariant::M2: return "M2 MAPPO";
    case ModelVariant::M3: return "M3 MAPPO + perfect opponent modelling";
    case ModelVariant::M4: return "M4 XP-MARL with random priorities";
    case ModelVariant::M5: return "M5 XP-MARL with communication noise";
  }
  return "?";
}

bool usesActionSlots(ModelVariant v) { return v != ModelVariant::M2; }
bool usesPriorityPolicy(ModelVariant v) { return v == ModelVariant::M1 || v == ModelVariant::M5; }
int decisionObservationSize(ModelVariant v) { return usesActionSlots(v) ? kXpObservationSize : kObservationSize; }

}  // namespace xpmarl
