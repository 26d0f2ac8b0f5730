# Filters
