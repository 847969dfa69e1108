"""The paper's experiments on the synthetic sets: dataset size, five methods, heterogeneity, mimed."""
