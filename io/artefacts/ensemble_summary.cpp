#include "io/artefacts/ensemble_summary.hpp"

#include <cmath>
#include <sstream>

#include "io/artefacts/artefact_common.hpp"
#include "io/cf_time.hpp"

namespace tideplan {
namespace {

std::string joined(const std::vector<RendezvousOdds>& odds, std::string RendezvousOdds::*field) {
  std::string out;
  for (const RendezvousOdds& o : odds) out += (out.empty() ? "" : ";") + o.*field;
  return out;
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ';');) out.push_back(item);
  return out;
}

}  // namespace

void define_ensemble_summary(NcFile& nc, const EnsembleSummary& e) {
  nc.put_att("", "ensemble_members", double(e.members));
  nc.put_att("", "ensemble_statistic", statistic_name(e.statistic));
  if (e.deadline) nc.put_att("", "ensemble_deadline", *e.deadline);  // seconds since 1970
  nc.define_dim("member", static_cast<std::size_t>(e.members));
  if (e.plan) {
    nc.define_var("ensemble_plan_own_feedback", NC_DOUBLE, {"member"});
    nc.put_att("ensemble_plan_own_feedback", "long_name",
               "time to target of the central best deployment steered by each member's own value function (missing: does not arrive)");
    nc.put_att("ensemble_plan_own_feedback", "units", "s");
    nc.define_var("ensemble_plan_headings", NC_DOUBLE, {"member"});
    nc.put_att("ensemble_plan_headings", "long_name",
               "time to target of the central best deployment flown by its planned headings in each member's currents (missing: aground or late)");
    nc.put_att("ensemble_plan_headings", "units", "s");
    nc.put_att("ensemble_plan_headings", "plan_x", e.plan->x_m);
    nc.put_att("ensemble_plan_headings", "plan_y", e.plan->y_m);
    nc.put_att("ensemble_plan_headings", "plan_departure", e.plan->departure);
    nc.put_att("ensemble_plan_headings", "plan_departure_units", kArtefactTimeUnits);
    nc.put_att("ensemble_plan_headings", "central_time_to_target", e.plan->central_time_s);
    nc.put_att("ensemble_plan_headings", "robust_departure", e.plan->robust_departure);
    nc.put_att("ensemble_plan_headings", "robust_time_to_target", e.plan->robust_time_s);
  }
  if (!e.rendezvous.empty()) {
    nc.define_dim("rendezvous_odds", e.rendezvous.size());
    nc.define_var("rendezvous_member_mismatch", NC_DOUBLE, {"rendezvous_odds", "member"});
    nc.put_att("rendezvous_member_mismatch", "long_name",
               "follower's arrival minus the leader's in each member (missing: one does not arrive)");
    nc.put_att("rendezvous_member_mismatch", "units", "s");
    nc.put_att("rendezvous_member_mismatch", "plans", joined(e.rendezvous, &RendezvousOdds::plan));
    nc.put_att("rendezvous_member_mismatch", "followers", joined(e.rendezvous, &RendezvousOdds::follower));
    std::vector<double> band, probability, members;
    for (const RendezvousOdds& o : e.rendezvous)
      band.push_back(o.band_s), probability.push_back(o.probability), members.push_back(o.members);
    nc.put_att("rendezvous_member_mismatch", "band", band);
    nc.put_att("rendezvous_member_mismatch", "probability_within_band", probability);
    nc.put_att("rendezvous_member_mismatch", "members_with_both_speeds", members);
  }
}

void write_ensemble_summary(NcFile& nc, const EnsembleSummary& e) {
  if (e.plan) {
    nc.write("ensemble_plan_own_feedback", e.plan->own_feedback_s.data());
    nc.write("ensemble_plan_headings", e.plan->plan_headings_s.data());
  }
  if (!e.rendezvous.empty()) {
    std::vector<double> all;
    for (const RendezvousOdds& o : e.rendezvous) all.insert(all.end(), o.mismatch_s.begin(), o.mismatch_s.end());
    nc.write("rendezvous_member_mismatch", all.data());
  }
}

std::optional<EnsembleSummary> read_ensemble_summary(const NcFile& nc) {
  const auto members = nc.number_att("", "ensemble_members");
  if (!members) return std::nullopt;
  EnsembleSummary e;
  e.members = static_cast<int>(*members);
  const std::string stat = nc.text_att("", "ensemble_statistic").value_or("mean");
  e.statistic = stat == "p90" ? MemberStatistic::p90 : stat == "worst" ? MemberStatistic::worst : MemberStatistic::mean;
  e.deadline = nc.number_att("", "ensemble_deadline");
  if (nc.has_var("ensemble_plan_headings")) {
    PlanUnderMembers p;
    p.own_feedback_s = nc.read_doubles("ensemble_plan_own_feedback");
    p.plan_headings_s = nc.read_doubles("ensemble_plan_headings");
    p.x_m = nc.number_att("ensemble_plan_headings", "plan_x").value_or(NAN);
    p.y_m = nc.number_att("ensemble_plan_headings", "plan_y").value_or(NAN);
    p.departure = nc.number_att("ensemble_plan_headings", "plan_departure").value_or(NAN);
    p.central_time_s = nc.number_att("ensemble_plan_headings", "central_time_to_target").value_or(NAN);
    p.robust_departure = nc.number_att("ensemble_plan_headings", "robust_departure").value_or(NAN);
    p.robust_time_s = nc.number_att("ensemble_plan_headings", "robust_time_to_target").value_or(NAN);
    e.plan = std::move(p);
  }
  if (nc.has_var("rendezvous_member_mismatch")) {
    const auto plans = split(nc.text_att("rendezvous_member_mismatch", "plans").value_or(""));
    const auto followers = split(nc.text_att("rendezvous_member_mismatch", "followers").value_or(""));
    const auto band = nc.numbers_att("rendezvous_member_mismatch", "band");
    const auto probability = nc.numbers_att("rendezvous_member_mismatch", "probability_within_band");
    const auto with = nc.numbers_att("rendezvous_member_mismatch", "members_with_both_speeds");
    const auto all = nc.read_doubles("rendezvous_member_mismatch");
    for (std::size_t k = 0; k < plans.size() && k < followers.size() && k < band.size(); ++k) {
      RendezvousOdds o{plans[k], followers[k], band[k], static_cast<int>(with.at(k)), probability.at(k), {}};
      o.mismatch_s.assign(all.begin() + k * e.members, all.begin() + (k + 1) * e.members);
      e.rendezvous.push_back(std::move(o));
    }
  }
  return e;
}

}  // namespace tideplan
