"""stickslip's figures, method chart, validation and movie: readers of the HDF5 layout in README.md
("Archive layout").

Python reads; it never re-implements. What a run was (its resolved job, the physical constants,
its point, its pooled PDFs) is stored in the file by the C++ side and taken from there:

  read/     the file as plain records: constants, runs, planned jobs, points (all job keys but
            the seed, by point_id) with their seed-pooled statistics from /campaign/table
  stats/    pure functions on those records: PDF distances, paired-by-seed deviations
  figures/  the paper's Figs. 3-10            (stickslip-figures, analysis/figures)
  method/   speed against accuracy of methods (stickslip-method-chart, analysis/method_chart)
  validation/ each method against the reference, with equivalence verdicts
                                              (stickslip-validation, analysis/validation)
  movie/    Fig. 1 and a stick-slip movie     (stickslip-movie, analysis/movie)
"""
