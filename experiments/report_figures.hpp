// The report's figures as gnuplot scripts: the paper's Figure 3 (speed and its submovement
// pulses) and Figure 4 (path with targets T and reach targets F; their timing), and the model's
// features (reaction times, reach duration and endpoint error against distance).
#pragma once

#include <string>
#include <vector>

#include "experiments/gnuplot.hpp"
#include "experiments/session_analysis.hpp"

namespace chaserig::experiments {

// The stretch of a session that Figures 3 and 4 show (a whole session is too dense to read).
struct TimeWindow {
  double from_s = 0.0;
  double length_s = 8.0;
  double to_s() const { return from_s + length_s; }
};

// The recorded speed, every fitted submovement's speed pulse, and their superposition.
GnuplotFigure speed_figure(const SessionAnalysis& s, const TimeWindow& w);
// The path in the screen plane, the targets shown T1.. and the fitted reach targets F1...
GnuplotFigure path_figure(const SessionAnalysis& s, const TimeWindow& w);
// When each target T was shown and each submovement ran to its F, linked to the target it serves.
GnuplotFigure timing_figure(const SessionAnalysis& s, const TimeWindow& w);
// Reaction times of the reached targets, with the model's t_reaction.
GnuplotFigure reaction_time_figure(const fitting::SubjectFeatures& f, const fitting::ModelFit& m);
// Primary reaches' duration against distance, T_reach = a l + b and its band +-eps_reach.
GnuplotFigure duration_figure(const fitting::SubjectFeatures& f, const fitting::ModelFit& m);
// Endpoint error per axis against distance, with +-eps_target(l).
GnuplotFigure endpoint_figure(const fitting::SubjectFeatures& f, const fitting::ModelFit& m);

struct SubjectModel {
  std::string subject;
  int n_sessions = 0;
  fitting::ModelFit model;
};
// Each subject's parameters, one panel per parameter, so their spread across subjects shows.
GnuplotFigure parameter_spread_figure(const std::vector<SubjectModel>& subjects);

}  // namespace chaserig::experiments
