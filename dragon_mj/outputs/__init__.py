"""What comes out: workbooks, result sets, figures, the report page, renders, sweeps."""
