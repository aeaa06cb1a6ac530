// Copyright (c) 2026 CGAL_bof contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The definitions of Method_registry (Index/Method_registry.h).
#ifndef CGAL_BOF_INDEX_INTERNAL_METHOD_REGISTRY_IMPL_H
#define CGAL_BOF_INDEX_INTERNAL_METHOD_REGISTRY_IMPL_H

#include <CGAL_bof/Index/Bof_encoder.h>
#include <CGAL_bof/Index/Hks_bof_encoder.h>
#include <CGAL_bof/Index/Method_registry.h>
#include <CGAL_bof/Index/Shapedna_encoder.h>

namespace CGAL_bof {

CGAL_BOF_INLINE Method_registry& Method_registry::instance()
{
  static Method_registry registry;
  return registry;
}

namespace internal {

// The registry entry of an encoder class with static train() and read().
template <class Encoder>
Method_entry library_method(const std::string& summary)
{
  Method_entry e;
  e.train = [](const std::vector<const Shape_description*>& t, const std::string& s, const Training_options& o) {
    return std::shared_ptr<const Shape_encoder>(Encoder::train(t, s, o));
  };
  e.read = [](Byte_reader& r, std::string& why) { return std::shared_ptr<const Shape_encoder>(Encoder::read(r, why)); };
  e.summary = summary;
  return e;
}

} // namespace internal

CGAL_BOF_INLINE Method_registry::Method_registry()
{
  m_entries["bof"] = internal::library_method<Bof_encoder>(
      "the bag of closed curves fused with the HKS bag (the library's default; options of Bof_configuration)");
  m_entries["bof-paper"] = internal::library_method<Bof_encoder>(
      "the bag of closed curves as the paper reads (32 keyshapes, hard votes, one band, L1-normalised)");
  m_entries["hks-bof"] = internal::library_method<Hks_bof_encoder>("the bag of heat kernel signatures (64 words, 16 times)");
  m_entries["shapedna"] = internal::library_method<Shapedna_encoder>("ShapeDNA: the first 50 normalised eigenvalues, L2");
}

CGAL_BOF_INLINE void Method_registry::add(const std::string& name, const Method_entry& entry)
{
  if(name.empty() || name.find(':') != std::string::npos)
    throw Invalid_input(name, "a method name must be non-empty and contain no ':'");
  if(!entry.train || !entry.read) throw Invalid_input(name, "a method needs both a train and a read function");
  std::lock_guard<std::mutex> lock(m_mutex);
  m_entries[name] = entry;
}

CGAL_BOF_INLINE std::vector<std::string> Method_registry::names() const
{
  std::lock_guard<std::mutex> lock(m_mutex);
  std::vector<std::string> out;
  for(const auto& e : m_entries) out.push_back(e.first);
  return out;
}

CGAL_BOF_INLINE std::string Method_registry::summary(const std::string& name) const
{
  std::lock_guard<std::mutex> lock(m_mutex);
  const auto it = m_entries.find(name);
  return it == m_entries.end() ? std::string() : it->second.summary;
}

CGAL_BOF_INLINE Method_entry Method_registry::entry(const std::string& name) const
{
  std::lock_guard<std::mutex> lock(m_mutex);
  const auto it = m_entries.find(name);
  return it == m_entries.end() ? Method_entry() : it->second;
}

CGAL_BOF_INLINE std::shared_ptr<const Shape_encoder> Method_registry::train(const std::vector<const Shape_description*>& training,
                                                                             const std::string& specification,
                                                                             const Training_options& options) const
{
  const std::string name = specification.substr(0, specification.find(':'));
  const Method_entry e = entry(name);
  if(!e.train)
  {
    std::string known;
    for(const std::string& n : names()) known += (known.empty() ? "" : ", ") + n;
    throw Invalid_input(specification, "unknown method '" + name + "' (known: " + known + ")");
  }
  std::shared_ptr<const Shape_encoder> enc = e.train(training, specification, options);
  if(!enc) throw Invalid_input(specification, "the method's training returned nothing");
  return enc;
}

CGAL_BOF_INLINE std::shared_ptr<const Shape_encoder> Method_registry::read(const std::string& name, internal::Byte_reader& in,
                                                                            std::string& why) const
{
  const Method_entry e = entry(name);
  if(!e.read) return (why = "method '" + name + "' is not registered in this program"), nullptr;
  return e.read(in, why);
}

CGAL_BOF_INLINE void register_bof_method(const Bof_stages& stages, const std::string& summary)
{
  if(stages.method.empty() || stages.method == "bof" || stages.method == "bof-paper")
    throw Invalid_input(stages.method.empty() ? std::string("(no name)") : stages.method,
                        "a method with stages of its own needs a name of its own (Bof_stages::method)");
  Method_entry entry;
  entry.train = [stages](const std::vector<const Shape_description*>& t, const std::string& spec, const Training_options& o) {
    return Bof_encoder::train(t, "bof" + spec.substr(stages.method.size()), o, nullptr, stages);
  };
  entry.read = [stages](internal::Byte_reader& in, std::string& why) { return Bof_encoder::read(in, why, stages); };
  entry.summary = summary;
  Method_registry::instance().add(stages.method, entry); // refuses a name with ':'
}

} // namespace CGAL_bof

#endif // CGAL_BOF_INDEX_INTERNAL_METHOD_REGISTRY_IMPL_H
