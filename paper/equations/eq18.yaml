id: "18"
section: "2.2"
latex: |
  F^L = \begin{cases} k^L (\Delta u)^L & (k^L (\Delta u)^L < R \mu^L \sigma^L) \\ R \mu^L \sigma^L & (k^L (\Delta u)^L \geq R \mu^L \sigma^L) \end{cases},
transcription_notes: []
items:
  - item: FL_elastic
    lhs: 'FL'
    rhs: 'kL*du_L'
    condition: 'kL*du_L < R*muL*sigmaL'
  - item: FL_cap
    lhs: 'FL'
    rhs: 'R*muL*sigmaL'
    condition: 'kL*du_L >= R*muL*sigmaL'
    note: 'R*muL*sigmaL is a force only if sigmaL is a force per unit length (N/m); the text calls sigmaL the maximum stress the lateral discs can provide.'
